// Initial particles (unless restarting): particlesFile, then the insertion
// stages in order, each optionally followed by settling and trimming.
//
// The preparation happens before the run: the DEM clock runs from the start
// time minus the stages' settling budget (their maxTime summed) and is set to
// the start time once the particles are prepared, so that the release is at
// the start time. Walls with activeFrom >= the start time are off while
// preparing; activeUntil <= the start time makes a wall for the preparation
// only.

// The settling stages' time steps and speeds (particle-steps/s), for
// postProcessing/runSummary
std::vector<scalar> demSettleTimeSteps;
std::vector<scalar> demSettleRates;
// The run's step as a fraction of the Rayleigh time of the smallest mobile
// particle present at the release (0: not known, e.g. on a restart)
scalar demRayleighFractionRun = 0;

if (!demRestart)
{
    const scalar tStart = runTime.value();
    const std::vector<demInsertionStage>& stages = demDict.insertion();
    const scalar settleBudget = dem::settlingBudget(stages);
    demSystem.setTime(tStart - settleBudget);
    if (settleBudget > 0)
    {
        Info<< "Preparation: the DEM clock starts at " << demSystem.time()
            << " s (the start time minus the settling budget, the stages'"
            << " maxTime summed) and is set to the start time " << tStart
            << " s at the release" << nl << endl;
    }

    if (!demDict.particlesFile().empty())
    {
        const label n = demDict.addParticlesFromFile(demSystem);
        Info<< "Added " << n << " particles from "
            << demDict.particlesFile() << endl;
    }

    for (std::size_t stagei = 0; stagei < stages.size(); ++stagei)
    {
        const demInsertionStage& stage = stages[stagei];
        Info<< "Insertion stage " << label(stagei) << ": "
            << label(stage.insertion.count) << " particles of group "
            << stage.insertion.group.c_str() << endl;

        dem::InsertionParams ins;
        scalar top = 0;
        try
        {
            ins = dem::placedInsertion(demSystem, stage, top);
        }
        catch (const dem::ParameterError& err)
        {
            demDict.fatal(err, label(stagei));
        }
        if (!stage.regionAboveGroup.empty())
        {
            Info<< "    region " << stage.regionGap << " m above the top of"
                << " group " << stage.regionAboveGroup.c_str()
                << " (max z + r = " << top << " m): its bottom at z = "
                << (
                       ins.region.shape == dem::InsertionRegion::Shape::box
                     ? ins.region.boxMin.z()
                     : ins.region.centre.z()
                   )
                << " m" << endl;
        }

        long inserted = 0;
        try
        {
            inserted = demSystem.insertRandom(ins);
        }
        catch (const dem::ParameterError& err)
        {
            demDict.fatal(err, label(stagei));
        }
        catch (const dem::SimulationError& err)
        {
            FatalIOErrorInFunction(demDict.insertionDict(label(stagei)))
                << "Insertion stage " << label(stagei) << " (insertion["
                << label(stagei) << "] in constant/demProperties) failed:"
                << nl << "    " << err.what() << nl
                << exit(FatalIOError);
        }
        Info<< "    inserted " << label(inserted) << ", "
            << label(demSystem.particles().size()) << " particles in total"
            << endl;
        if (inserted < ins.count)
        {
            WarningInFunction
                << "Insertion stage " << label(stagei) << " placed only "
                << label(inserted) << " of " << label(ins.count)
                << " particles" << endl;
        }

        if (stage.settle.enabled)
        {
            // A derived time step follows the particles present: a packing
            // settles with its own step, not with that of fines to come
            // (settle.rayleighFraction, when given, also with a given
            // simulation.timeStep: the same packing whatever the run's step)
            const scalar settleDeltaT =
                dem::settlingTimeStep
                (
                    demSystem,
                    stage.settle,
                    demDict.simulation(),
                    demDeltaT
                );
            const scalar settleFraction =
                stage.settle.rayleighFraction > 0
              ? stage.settle.rayleighFraction
              : demDict.simulation().rayleighFraction;
            Info<< "    settling with the DEM time step " << settleDeltaT
                << " s (rayleighFraction " << settleFraction
                << " x the Rayleigh time "
                << demSystem.rayleighTimeMin() << " s of the smallest mobile"
                << " particle present)" << endl;

            // a progress line every 10 s of wall time (a large packing
            // settles for minutes)
            const auto settleProgress = [&](const dem::SettleProgress& p)
            {
                Info<< "    settling: " << p.time << " s of at most "
                    << stage.settle.maxTime << " s, kinetic energy "
                    << p.kineticEnergy << " J per mobile particle (threshold "
                    << stage.settle.threshold << "), " << label(p.steps)
                    << " steps in " << formatDuration(p.wallSeconds).c_str()
                    << endl;
            };
            dem::SettleReport settled;
            try
            {
                settled = dem::settleStage
                (
                    demSystem, stage, settleDeltaT, demDeltaT, settleProgress
                );
            }
            catch (const dem::ParameterError& err)
            {
                demDict.fatal(err, label(stagei));
            }
            catch (const dem::SimulationError& err)
            {
                demFatal(err, "while settling");
            }
            demSettleTimeSteps.push_back(settleDeltaT);
            demSettleRates.push_back
            (
                settled.wallSeconds > 0
              ? scalar(demSystem.particles().size())
               *settled.steps/settled.wallSeconds
              : 0
            );
            const scalar nMobile = max(scalar(1), scalar(settled.mobile));
            Info<< "    settling: " << settled.time << " s, "
                << label(settled.steps) << " steps in "
                << formatDuration(settled.wallSeconds).c_str() << " ("
                << (
                       settled.wallSeconds > 0
                     ? scalar(demSystem.particles().size())
                      *settled.steps/settled.wallSeconds
                     : 0
                   )
                << " particle-steps/s), kinetic energy "
                << settled.kineticEnergy << " J" << endl;
            if (!settled.settled)
            {
                WarningInFunction
                    << "Insertion stage " << label(stagei) << " did not"
                    << " settle below " << stage.settle.threshold
                    << " J per particle within maxTime "
                    << stage.settle.maxTime << " s (kinetic energy per"
                    << " particle " << settled.kineticEnergy/nMobile
                    << " J)" << endl;
            }
            if (stage.settle.freeze)
            {
                Info<< "    group " << ins.group.c_str() << " frozen"
                    << (settled.settled ? "" : " (not settled)") << endl;
            }
        }

        if (stage.trim.enabled)
        {
            const dem::TrimReport trim = dem::trimStage(demSystem, stage);
            Info<< "    trim: removed " << label(trim.removed)
                << " particles of group " << stage.trim.group.c_str()
                << " with centres above z = " << stage.trim.above << " m; "
                << label(trim.left) << " left";
            if (trim.left)
            {
                Info<< ", their top surface (max z + r) at " << trim.top
                    << " m";
            }
            Info<< endl;
            if (trim.removed == 0)
            {
                WarningInFunction
                    << "insertion[" << label(stagei) << "].trim removed no"
                    << " particle: the group " << stage.trim.group.c_str()
                    << " lies below z = " << stage.trim.above << " m, so the"
                    << " bed is lower than the trim height" << endl;
            }
        }
    }

    if (demSystem.particles().size() == 0)
    {
        WarningInFunction
            << "No particles: give insertion stages or particlesFile in"
            << " constant/demProperties" << endl;
    }

    if (demSystem.time() != tStart)
    {
        Info<< "Preparation took " << demSystem.time() - (tStart - settleBudget)
            << " s of DEM time; the DEM clock is set to the start time "
            << tStart << " s (the release)" << nl;
    }
    demSystem.setTime(tStart);
    const scalar tRayleighRun = demSystem.rayleighTimeMin();
    Info<< "DEM time step of the run " << demDeltaT << " s";
    if (tRayleighRun > 0)
    {
        demRayleighFractionRun = demDeltaT/tRayleighRun;
        Info<< " = " << demDeltaT/tRayleighRun << " x the Rayleigh time "
            << tRayleighRun << " s of the smallest mobile particle present";
    }
    Info<< nl;
}

demPrepared = true;
Info<< "DEM: " << label(demSystem.particles().size()) << " particles at"
    << " time " << runTime.timeName() << nl << endl;

if (!demRestart)
{
    demOut.writeParticles(demSystem);
}
