// Restart from the latest good state. Before anything is read from the start
// folder (mesh, gas fields, DEM checkpoint), its DEM checkpoint
// <startTime>/dem/state.bin is checked (length and checksum). If it is
// damaged (a write cut short by a kill or a full disk, a bad copy), or
// missing from a folder that a run wrote (uniform/time, or a temporary
// checkpoint left by a cut write), the run starts instead from the newest
// earlier time folder whose checkpoint is intact, DEM and gas fields alike,
// and says so. It never starts afresh on its own: with no intact earlier
// checkpoint it stops, naming what it found. Nothing is removed; the later
// folders are overwritten as the run reaches their times again.
{
    const fileName startCheckpoint(demOutput::checkpointPath(runTime));

    // Why a checkpoint cannot be restarted from; empty: it can
    auto checkpointProblem = [](const fileName& path) -> std::string
    {
        try
        {
            dem::System::verifyCheckpoint(path);
        }
        catch (const dem::IoError& err)
        {
            return err.what();
        }
        return std::string();
    };

    std::string problem;
    if (isFile(startCheckpoint))
    {
        problem = checkpointProblem(startCheckpoint);
    }
    else if (isFile(dem::temporaryName(startCheckpoint)))
    {
        problem =
            startCheckpoint + ": missing; "
          + dem::temporaryName(startCheckpoint)
          + " is there: the write of the checkpoint was cut short";
    }
    else if (isFile(runTime.timePath()/"uniform"/"time"))
    {
        // Written by a run (OpenFOAM's uniform/time) without a checkpoint:
        // a write cut short between the gas fields and the checkpoint (the
        // checkpoint is written last), if an earlier write has one
        for (const instant& t : runTime.times())
        {
            if
            (
                t.value() < runTime.value() - 1e-9*runTime.deltaTValue()
             && isFile(runTime.path()/t.name()/"dem"/"state.bin")
            )
            {
                problem =
                    startCheckpoint + ": missing, although "
                  + runTime.timeName() + "/uniform/time says a run wrote"
                    " this folder and earlier folders hold a checkpoint:"
                    " the write was cut short";
                break;
            }
        }
    }

    if (!problem.empty())
    {
        WarningInFunction
            << "Restart: the checkpoint of the start time "
            << runTime.timeName() << " cannot be used:" << nl
            << "    " << problem.c_str() << endl;

        // The newest earlier folder with an intact checkpoint
        const instantList times(runTime.times());
        const scalar tStart = runTime.value();
        label found = -1;
        std::vector<std::string> alsoDamaged;
        for (label i = times.size() - 1; i >= 0 && found < 0; --i)
        {
            if
            (
                times[i].name() == runTime.constant()
             || !(times[i].value() < tStart - 1e-9*runTime.deltaTValue())
            )
            {
                continue;
            }
            const fileName cp(runTime.path()/times[i].name()/"dem"/"state.bin");
            if (!isFile(cp))
            {
                continue;
            }
            const std::string why = checkpointProblem(cp);
            if (why.empty())
            {
                found = i;
            }
            else
            {
                alsoDamaged.push_back(why);
                Info<< "    earlier checkpoint damaged too: " << why.c_str()
                    << endl;
            }
        }

        if (found < 0)
        {
            FatalErrorInFunction
                << "Cannot restart at time " << runTime.timeName() << ":"
                << nl << "    " << problem.c_str() << nl
                << "    and no earlier time folder holds an intact"
                << " checkpoint (" << label(alsoDamaged.size())
                << " damaged). Nothing was changed or removed." << nl
                << "    To run the case from its beginning instead, set"
                << " startFrom startTime; and the startTime of the first"
                << " run in system/controlDict (the time folders are"
                << " rewritten as the run reaches them; copy the case"
                << " first to keep them)."
                << nl << exit(FatalError);
        }

        const word damagedTime(runTime.timeName());
        runTime.moveStartTo(times[found]);
        Info<< "Restart: starting from time " << runTime.timeName()
            << " instead of " << damagedTime << ", the newest time folder"
            << " with an intact checkpoint (" << runTime.timeName()
            << "/dem/state.bin; the OpenFOAM fields are read from "
            << runTime.timeName() << " too)." << nl
            << "    Nothing is removed: the later folders are kept, and those"
            << " at write times are rewritten as the run reaches them."
            << nl << endl;
    }
}
