// Restart: a checkpoint in the start time's folder (<time>/dem/state.bin,
// e.g. with startFrom latestTime) replaces the insertion stages. The start
// time was chosen by selectStartTime.H: its checkpoint is intact, or it has
// none (a run from the beginning).

const fileName demCheckpoint(demOutput::checkpointPath(runTime));
const bool demRestart = isFile(demCheckpoint);
if (demRestart)
{
    Info<< "Restarting the DEM from " << demCheckpoint
        << " (insertion stages and particlesFile skipped)" << endl;
    try
    {
        demSystem.readCheckpoint(demCheckpoint);
    }
    catch (const dem::CheckpointDamaged& err)
    {
        // Verified intact by selectStartTime.H, so a file of the previous
        // format (no checksum) found damaged while read
        FatalErrorInFunction
            << "Cannot restart from " << demCheckpoint << ":" << nl
            << "    " << err.what() << nl
            << "    Restart from an earlier time folder whose checkpoint is"
            << " intact: in system/controlDict, startFrom startTime; and"
            << " startTime <that time>. Nothing was changed or removed."
            << nl << exit(FatalError);
    }
    catch (const std::exception& err)
    {
        // Intact, but not of this case (materials, groups or walls changed)
        FatalErrorInFunction
            << "Cannot restart from " << demCheckpoint << ":" << nl
            << "    " << err.what() << nl
            << "    The checkpoint is intact but does not fit this case:"
            << " constant/demProperties changed since it was written?"
            << " Restore the materials, groups and walls of the run that"
            << " wrote it, or run the changed case in a copy of the case"
            << " without its time folders. Nothing was changed or removed."
            << nl << exit(FatalError);
    }
    // The time step follows this run's deltaT (the same as before unless
    // controlDict or demProperties changed)
    demSystem.setTimeStep(demDeltaT);
    Info<< "    DEM time " << demSystem.time() << " s, "
        << demSystem.stepCount() << " steps, "
        << demSystem.particles().size() << " particles" << nl << endl;
}
