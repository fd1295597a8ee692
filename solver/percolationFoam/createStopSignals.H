// Stop and write on a signal (stopOnSignals in constant/demProperties,
// default (TERM USR1)): recorded by the handler, acted on after the current
// outer step (see the time loop). A signal received while the particles are
// prepared (insertion, settling) is acted on after the first outer step.

stopSignals::install(demDict.stopOnSignals());
if (demDict.stopOnSignals().size())
{
    Info<< "stopOnSignals:";
    for (const word& s : demDict.stopOnSignals())
    {
        Info<< " SIG" << s;
    }
    Info<< " end the run after the current step, writing the full state"
        << endl;
}
