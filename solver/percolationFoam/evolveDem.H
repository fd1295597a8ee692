// One outer step of the DEM: nDemSubSteps steps, exit events, progress.
{
    const auto wall0 = std::chrono::steady_clock::now();
    try
    {
        if (demSystem.particles().size() == 0 && demDict.feed().enabled)
        {
            // Nothing fed yet (or everything left): the DEM clock follows
            demSystem.setTime(runTime.value());
        }
        else if (demDomainsPtr)
        {
            demDomainsPtr->advance(demSystem, nDemSubSteps, demFed);
        }
        else
        {
            demSystem.step(nDemSubSteps);
        }
    }
    catch (const dem::SimulationError& err)
    {
        demFatal(err, "in the time loop");
    }
    const double wall =
        std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - wall0
        ).count();
    demWallTotal += wall;

    demOut.writeExits(demSystem);

    const label nParticles = label(demSystem.particles().size());
    const scalar done = runTime.value() - runTime.startTime().value();
    const scalar left = runTime.endTime().value() - runTime.value();
    const double eta = done > 0 ? demWallTotal*left/done : 0;
    const dem::SystemStats& stats = demSystem.stats();

    Info<< "DEM: " << nDemSubSteps << " steps (" << label(demSystem.stepCount())
        << " in total), DEM time " << demSystem.time() << " s" << nl
        << "    particles " << nParticles
        << ", contacts " << label(stats.activeContacts)
        << ", wall contacts " << label(stats.wallContacts);
    if (demSystem.exitParams().enabled)
    {
        Info<< ", exits " << label(demSystem.exits().size());
    }
    Info<< nl
        << "    kinetic energy " << demSystem.kineticEnergy() << " J" << nl
        << "    "
        << (wall > 0 ? scalar(nParticles)*scalar(nDemSubSteps)/wall : 0)
        << " particle-steps/s, ETA " << formatDuration(eta).c_str()
        << nl << endl;
}
