/*---------------------------------------------------------------------------*\
Description
    Stop and write on a signal (stopOnSignals in constant/demProperties;
    default TERM and USR1, as a batch system sends at a job's time limit):
    the handler only records the signal; the time loop sees it after the
    current outer step, writes the full state at that time (checkpoint,
    .vtp, gas fields, statistics) and ends cleanly, as at endTime. Further
    signals of the list while it does so are ignored; the others keep
    their default action.

\*---------------------------------------------------------------------------*/

#ifndef stopSignals_H
#define stopSignals_H

#include "wordList.H"

namespace Foam
{

//- The names stopOnSignals accepts: TERM INT HUP USR1 USR2 XCPU
wordList demSignalNames();

namespace stopSignals
{

//- Install the handler for the named signals (names of demSignalNames)
void install(const wordList& names);

//- The first signal received since install, 0 if none
int received();

//- "SIGTERM" for SIGTERM
word name(int signo);

} // End namespace stopSignals

} // End namespace Foam

#endif

// ************************************************************************* //
