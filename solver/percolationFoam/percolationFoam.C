/*---------------------------------------------------------------------------*\
Application
    percolationFoam

Group
    grpLagrangianSolvers

Description
    Percolation of fines through a packed bed: the particles are advanced by
    demLib (Hertz contacts with Mindlin-type friction, rolling resistance,
    walls, sieves and an exit plane), the gas by OpenFOAM.

    The OpenFOAM time loop is the outer loop; each outer step (controlDict
    deltaT) advances the DEM by a fixed number of DEM steps, then logs
    progress and, at write times, writes the particles
    (VTK/particles_<timeIndex>.vtp, VTK/particles.pvd) and a checkpoint
    (<time>/dem/state.bin) from which a run started at that time continues
    exactly. Every such file is written crash-safe (a temporary file renamed
    over it); the checkpoint, written last, carries its length and checksum.
    A restart whose start folder's checkpoint is damaged starts from the
    newest earlier folder with an intact one (selectStartTime.H). A signal
    of stopOnSignals (default TERM, USR1) ends the run after its current
    outer step with the full state written.

    Gas off: the mesh is read but no gas equation is solved.

    Gas on (gasPhase): each outer step is a gas step; first the void
    fraction and the drag coefficients from the particles, one PIMPLE step
    of the volume-averaged gas (model A) with the drag implicit, then each
    particle's drag and pressure-gradient force, held over the DEM steps of
    the outer step (gasCoeffs.couplingInterval of them).

    The particles are prepared before the run (insertion stages, settling,
    trimming) and released at the start time. Optional: a continuous feed
    of particles during the run with its hold-up statistics
    (postProcessing/holdUp/<t0>/, holdUpStatistics), in-run percolation
    statistics (postProcessing/percolation/<t0>/) and an end condition
    besides endTime (stopWhen: a group is empty, or none of it has left
    for a given time); the final state is written when the run ends either
    way.

    Parallel (decomposePar, then mpirun -np N percolationFoam -parallel,
    then reconstructPar): the gas is solved on OpenFOAM's decomposition of
    the mesh; the DEM is the same on every rank (each advances all the
    particles, with the same forces, so the ranks hold the same state bit
    for bit): a particle's satellite points are located on the rank whose
    cells hold them, each rank deposits their volume and drag in its own
    cells, and the per-particle sums (gas velocity, void fraction and
    pressure gradient seen, drag) are added over the ranks, so that every
    rank sets the same forces. The master alone writes the DEM outputs,
    into the case itself, as a serial run (demOutput). OpenMP threads
    default to one per rank. Decisions to stop (signals) are taken by all
    ranks together.

    Input: constant/demProperties (see demProperties.example).

\*---------------------------------------------------------------------------*/

#include "demLib/Error.hpp"
#include "demLib/System.hpp"
#include "demLib/TimeStep.hpp"

#include "fvCFD.H"

#include "demOutput.H"
#include "demProperties.H"
#include "gasPhase.H"
#include "percolationStatistics.H"
#include "holdUpStatistics.H"
#include "stopCondition.H"
#include "stopSignals.H"
#include "demRunTime.H"
#include "demDomains.H"
#include "demLib/AtomicFile.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <omp.h>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

//- Wall-clock duration as h:mm:ss
static std::string formatDuration(double seconds)
{
    const long s = std::lround(std::max(seconds, 0.0));
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", s/3600, s/60%60, s%60);
    return buf;
}


// * * * * * * * * * * * * * * * * * * Main  * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Percolation of fines through a packed bed: DEM (demLib) with"
        " the gas off or on; constant/demProperties sets up the particles"
        " and the gas."
    );
    argList::addBoolOption
    (
        "checkOnly",
        "Read and check constant/demProperties, set up the DEM system and"
        " its time step, then stop (no particle is inserted)"
    );

    #include "setRootCaseLists.H"
    #include "createDemTime.H"
    #include "selectStartTime.H"
    #include "createMesh.H"
    #include "createFields.H"
    #include "setDemTimeStep.H"

    if (args.found("checkOnly"))
    {
        Info<< "constant/demProperties is valid (-checkOnly)\n" << endl;
        Info<< "End\n" << endl;
        return 0;
    }

    #include "createStopSignals.H"
    #include "readDemCheckpoint.H"
    #include "createDemOutput.H"
    #include "createParticles.H"
    #include "createPercolationStatistics.H"

    // The continuous feed and its hold-up (feed, holdUp in demProperties)
    holdUpStatistics demHoldUp(runTime, demDict, demSystem, demRestart);
    #include "createStopWhen.H"
    #include "createGas.H"

    Info<< "\nStarting time loop\n" << endl;

    // Wall-clock seconds of the time loop and of its writes (fields,
    // particles, checkpoints), for the breakdown at the end (reportEnd.H)
    using demClock = std::chrono::steady_clock;
    const demClock::time_point demLoopStart = demClock::now();
    double demWriteWall = 0;

    const long demSteps0 = demSystem.stepCount();
    // The signal that stopped the run (0: none), the same on every rank
    int demStopSignal = 0;
    while (demStopped == stopCondition::none && runTime.run())
    {
        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // The feed's particles due by the end of this step
        long demFed = 0;
        try
        {
            demFed = demHoldUp.feed(demSystem);
            if (demFed > 0)
            {
                Info<< "Feed: " << label(demFed) << " particles inserted"
                    << endl;
            }
        }
        catch (const dem::SimulationError& err)
        {
            demFatal(err, "feeding particles (feed)");
        }

        if (gas.valid())
        {
            gas->evolve
            (
                demSystem,
                demDomainsPtr
              ? demDomainsPtr->forceOwners(demSystem, demFed)
              : nullptr
            );
        }

        #include "evolveDem.H"

        if (demStats.valid())
        {
            demStats->sample(demSystem);
        }
        demHoldUp.sample(demSystem);

        demStopped = demStopReason();
        // A signal may reach some ranks only (mpirun forwards USR1 and USR2
        // to all; a batch system may signal one): all stop together
        int demSignal = stopSignals::received();
        if (Pstream::parRun())
        {
            reduce(demSignal, maxOp<int>());
        }
        if (demStopped == stopCondition::none && demSignal)
        {
            demStopped = stopCondition::signal;
            demStopSignal = demSignal;
            Info<< stopSignals::name(demSignal).c_str()
                << " received: stopping at time " << runTime.timeName()
                << ", the end of this step, with the full state written"
                << " (stopOnSignals)" << nl << endl;
        }
        const bool lastStep =
            demStopped != stopCondition::none
         || runTime.value() >= runTime.endTime().value() - 0.5*outerDeltaT;
        const demClock::time_point write0 = demClock::now();
        if (lastStep)
        {
            // The final state, whether or not a write time
            if (demStats.valid())
            {
                demStats->sampleFinal(demSystem);
            }
            demHoldUp.sampleFinal(demSystem);
            if (demDomainsPtr)
            {
                demDomainsPtr->completeView(demSystem);
            }
            runTime.writeAndEnd();
            demOut.write(demSystem);
        }
        else
        {
            // The gas fields first, the DEM checkpoint last: an intact
            // checkpoint in a time folder means the folder is complete
            runTime.write();
            if (runTime.writeTime())
            {
                if (demDomainsPtr)
                {
                    demDomainsPtr->completeView(demSystem);
                }
                demOut.write(demSystem);
            }
        }
        demWriteWall +=
            std::chrono::duration<double>(demClock::now() - write0).count();

        runTime.printExecutionTime(Info);
    }

    const double demLoopWall =
        std::chrono::duration<double>(demClock::now() - demLoopStart).count();

    #include "reportEnd.H"

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
