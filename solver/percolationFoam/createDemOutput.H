// Output of the DEM side, and what to do when the DEM cannot go on.

demOutput demOut(runTime, demSystem, demRestart);

// With the gas on, each .vtp carries the drag and the pressure-gradient force
// of each particle (zero before the first gas step)
if (demDict.gasParams().enabled)
{
    auto zeros = std::make_shared<std::vector<dem::Vec3>>();
    demOut.setExtraArrays
    (
        [&gas, zeros](const dem::System& s)
        {
            if (gas.valid())
            {
                return gas->vtpArrays(s);
            }
            zeros->assign(s.particles().size(), dem::Vec3::Zero());
            return std::vector<dem::VtpVectorArray>
            {
                {"drag", zeros.get()},
                {"pressureGradientForce", zeros.get()}
            };
        }
    );
}

// True once the particles are prepared (insertion and settling done)
bool demPrepared = false;

// On a dem::SimulationError: write the state at the DEM's current time
// (.vtp and checkpoint), then stop with demLib's message. A failure while
// preparing the particles writes its checkpoint as <startTime>/dem/failed.bin,
// which a restart does not pick up (the stages left would be skipped); so
// does a failure of a divided DEM whose view lacks the contact histories
// (demDomains::completeView: a restart continues from the last write).
auto demFatal = [&](const dem::SimulationError& err, const char* during)
{
    // An error may stop one rank only: its .vtp without the forces the
    // other ranks hold (no collective on this path)
    if (gas.valid())
    {
        gas->outputLocally();
    }
    fileName checkpoint;
    if (demPrepared && (!demDomainsPtr || demDomainsPtr->viewComplete()))
    {
        runTime.setTime(demSystem.time(), runTime.timeIndex());
        Info<< nl << "DEM failed " << during << " at time "
            << runTime.timeName() << ": writing the state" << endl;
        runTime.writeNow();
        demOut.write(demSystem);
        checkpoint = runTime.timeName()/"dem"/"state.bin";
    }
    else
    {
        Info<< nl << "DEM failed " << during << ": writing the state" << endl;
        demOut.writeParticles(demSystem);
        checkpoint = runTime.timeName()/"dem"/"failed.bin";
        if (demOutput::writes())
        {
            const fileName casePath(demOutput::casePath(runTime));
            mkDir(casePath/checkpoint.path());
            demSystem.writeCheckpoint(casePath/checkpoint);
        }
    }

    FatalErrorInFunction
        << "DEM simulation error " << during << " at DEM time "
        << demSystem.time() << " s (" << label(demSystem.stepCount())
        << " steps):" << nl
        << "    " << err.what() << nl
        << "    The state is in VTK/particles_" << runTime.timeIndex()
        << ".vtp and " << checkpoint.c_str() << nl
        << exit(FatalError);
};
