// How the run ended, the exits of each group and the DEM's speed.
{
    Info<< nl << "Run ended at time " << runTime.timeName() << ": ";
    if (demStopped == stopCondition::groupEmpty)
    {
        Info<< "no particle of group " << demStopGroup << " left"
            << " (stopWhen groupEmpty " << demStopGroup << ")" << endl;
    }
    else if (demStopped == stopCondition::noExit)
    {
        Info<< "no particle of group " << demStopGroup << " has left for "
            << runTime.value() - demLastExit() << " s, since the last one"
            << " at " << demLastExit() << " s; "
            << label(demSystem.count(demStopGroupi)) << " left, trapped"
            << " in the bed (stopWhen noExitFor " << demStop.noExitFor << ")"
            << endl;
    }
    else if (demStopped == stopCondition::signal)
    {
        Info<< stopSignals::name(demStopSignal).c_str()
            << " received (stopOnSignals): the full state is written at "
            << runTime.timeName() << "; run percolationFoam again"
            << " (startFrom latestTime) to continue" << endl;
    }
    else
    {
        Info<< "endTime";
        if (demStopGroupi >= 0)
        {
            Info<< ", with " << label(demSystem.count(demStopGroupi))
                << " particles of group " << demStopGroup << " left"
                << " (stopWhen not reached)";
        }
        Info<< endl;
    }

    for (std::size_t g = 0; g < demSystem.groups().size(); ++g)
    {
        label n = 0;
        scalar tSum = 0;
        scalar tMin = GREAT;
        scalar tMax = -GREAT;
        for (const dem::ExitEvent& e : demSystem.exits())
        {
            if (e.group == int(g))
            {
                ++n;
                tSum += e.time;
                tMin = min(tMin, e.time);
                tMax = max(tMax, e.time);
            }
        }
        if (n)
        {
            Info<< "Group " << demSystem.groups()[g].name.c_str() << ": "
                << n << " exited, "
                << label(demSystem.count(int(g))) << " left; exit times"
                << " (run time) first " << tMin << " s, mean " << tSum/n
                << " s, last " << tMax << " s" << endl;
        }
    }

    if (demDomainsPtr)
    {
        demDomainsPtr->report();
    }

    const long steps = demSystem.stepCount() - demSteps0;
    Info<< "DEM: " << label(steps) << " steps in the time loop in "
        << formatDuration(demWallTotal).c_str() << " ("
        << (demWallTotal > 0 ? scalar(steps)/demWallTotal : 0)
        << " steps/s)" << nl;
    // simulation.threads 0: how the thread count was chosen
    if (const dem::ThreadTuner* tuner = demSystem.threadTuner())
    {
        const long one = tuner->stepsOn(0);
        const long several = tuner->stepsOn(1);
        Info<< "DEM threads (timed, simulation.threads 0): "
            << label(tuner->measurements()) << " measurements; "
            << label(one) << " steps on 1 thread, " << label(several)
            << " on " << tuner->several() << " ("
            << (one + several > 0 ? 100.0*several/(one + several) : 0)
            << " %); at the last measurement " << tuner->several()
            << " threads ran at " << tuner->lastSpeedUp()
            << " x one thread" << nl;
    }
    Info<< endl;

    // Where the time loop's wall time went: the DEM steps, each part of the
    // gas steps, the writes, the rest (statistics, exits, the log)
    std::vector<std::pair<std::string, scalar>> demParts;
    demParts.emplace_back("dem", demWallTotal);
    if (gas.valid())
    {
        for (const auto& part : gas->wallTimes())
        {
            demParts.push_back(part);
        }
    }
    demParts.emplace_back("write", demWriteWall);
    {
        scalar accounted = 0;
        for (const auto& part : demParts)
        {
            accounted += part.second;
        }
        demParts.emplace_back("other", max(scalar(0), demLoopWall - accounted));
    }
    if (gas.valid() && Pstream::parRun())
    {
        // The coupling's messages of each rank
        List<scalar> bytes(Pstream::nProcs(), scalar(0));
        bytes[Pstream::myProcNo()] = gas->couplingBytesPerStep();
        Pstream::gatherList(bytes);
        Info<< "Parallel coupling: kB sent per gas step by each rank:";
        forAll(bytes, r)
        {
            Info<< " " << bytes[r]/1024;
        }
        Info<< nl << endl;
    }
    Info<< "Wall time of the time loop " << demLoopWall << " s:";
    for (const auto& part : demParts)
    {
        Info<< " " << part.first.c_str() << " " << part.second << " s ("
            << (demLoopWall > 0 ? 100*part.second/demLoopWall : 0) << " %)";
    }
    Info<< nl << endl;

    // The master writes (parallel)
    if (demOutput::writes())
    {
        // The same as key value lines (postProcessing/runSummary/<t0>/
        // runSummary.dat), for the case scripts (etc/RunFunctions)
        OFstream summary
        (
            demOutput::seriesDir(runTime, "runSummary", demRestart)
           /"runSummary.dat"
        );
        summary.precision(10);
        summary
            << "# How the run ended and the DEM's speed (percolationFoam)" << nl
            << "endTime " << runTime.value() << nl
            << "stopCondition "
            << (
                   demStopped == stopCondition::groupEmpty ? "groupEmpty"
                 : demStopped == stopCondition::noExit ? "noExit"
                 : demStopped == stopCondition::signal ? "signal"
                 : "endTime"
               )
            << nl;
        if (demStopped == stopCondition::signal)
        {
            summary
                << "stopSignal "
                << stopSignals::name(demStopSignal).c_str() << nl;
        }
        if (demStopGroupi >= 0)
        {
            summary
                << "stopGroup " << demStopGroup << nl
                << "stopGroupLeft " << label(demSystem.count(demStopGroupi)) << nl
                << "stopGroupLastExit " << demLastExit() << nl
                << "stopNoExitFor " << demStop.noExitFor << nl;
        }
        for (std::size_t g = 0; g < demSystem.groups().size(); ++g)
        {
            label n = 0;
            for (const dem::ExitEvent& e : demSystem.exits())
            {
                n += (e.group == int(g)) ? 1 : 0;
            }
            const std::string& name = demSystem.groups()[g].name;
            summary
                << "exited." << name.c_str() << " " << n << nl
                << "left." << name.c_str() << " "
                << label(demSystem.count(int(g))) << nl;
        }
        summary
            << "demTimeStep " << demDeltaT << nl
            << "demRayleighFraction " << demRayleighFractionRun << nl
            << "demSteps " << label(steps) << nl
            << "demWallSeconds " << demWallTotal << nl
            << "demStepsPerSecond "
            << (demWallTotal > 0 ? scalar(steps)/demWallTotal : 0) << nl
            << "loopWallSeconds " << demLoopWall << nl;
        if (const dem::ThreadTuner* tuner = demSystem.threadTuner())
        {
            summary
                << "threadsMeasurements " << label(tuner->measurements()) << nl
                << "threadsStepsOnOne " << label(tuner->stepsOn(0)) << nl
                << "threadsStepsOnSeveral " << label(tuner->stepsOn(1)) << nl
                << "threadsSeveral " << tuner->several() << nl
                << "threadsLastSpeedUp " << tuner->lastSpeedUp() << nl;
        }
        for (const auto& part : demParts)
        {
            summary
                << "loopWallSeconds." << part.first.c_str() << " "
                << part.second << nl;
        }
        for (std::size_t k = 0; k < demSettleTimeSteps.size(); ++k)
        {
            summary
                << "settleTimeStep." << label(k) << " " << demSettleTimeSteps[k]
                << nl
                << "settleParticleStepsPerSecond." << label(k) << " "
                << demSettleRates[k] << nl;
        }
    }
}
