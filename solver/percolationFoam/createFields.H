// The fields of the run: constant/demProperties and the dem::System (every
// parameter is checked here, before any particle exists), and the gas of the
// coupled mode: its fields U, p, voidfraction live in gasPhase, created by
// createGas.H once the particles are prepared (the void fraction needs them).

Info<< "Reading demProperties\n" << endl;
demProperties demDict(runTime);
demDict.checkPatches(mesh.boundaryMesh());

if (!demDict.gasParams().enabled)
{
    Info<< "Gas: " << demDict.gas() << " (the mesh, "
        << returnReduce(mesh.nCells(), sumOp<label>())
        << " cells, is read for the coupled mode; no gas equation is solved)"
        << nl << endl;
}

// OpenMP threads: in a parallel run one per rank unless simulation.threads
// asks for more (every rank advances the whole DEM)
dem::SimulationParams demSimulation(demDict.simulation());
if (Pstream::parRun() && demSimulation.threads == 0)
{
    demSimulation.threads = 1;
}

std::unique_ptr<dem::System> demSystemPtr;
try
{
    demSystemPtr.reset
    (
        new dem::System
        (
            demSimulation,
            demDict.materials(),
            demDict.groups(),
            demDict.walls(),
            demDict.exitParams()
        )
    );
}
catch (const dem::ParameterError& err)
{
    demDict.fatal(err);
}
dem::System& demSystem = *demSystemPtr;

Info<< "DEM: " << demSystem.materials().size() << " material(s), "
    << demSystem.groups().size() << " particle group(s), "
    << demSystem.walls().size() << " wall(s), exit plane "
    << (demSystem.exitParams().enabled ? "on" : "off") << nl;
for (const dem::WallParams& w : demSystem.walls())
{
    Info<< "    wall " << w.name.c_str() << " ("
        << dem::wallTypeNames()[static_cast<std::size_t>(w.type)].c_str()
        << ")" << nl;
}
Info<< "DEM: OpenMP threads ";
if (demSimulation.threads > 0)
{
    Info<< demSimulation.threads << " (simulation.threads "
        << demDict.simulation().threads
        << (
               Pstream::parRun() && demDict.simulation().threads == 0
             ? "; 0: one thread per rank in a parallel run)"
             : ")"
           );
}
else
{
    Info<< "1 or " << omp_get_max_threads()
        << ", the faster, timed during the run from "
        << label(dem::measuredThreadsFrom)
        << " mobile particles (simulation.threads 0)";
}
Info<< nl;
// The DEM divided among the ranks (simulation.parallel domains) or the
// same on every rank (replicated)
std::unique_ptr<demDomains> demDomainsPtr;
if (Pstream::parRun())
{
    const word& mode = demDict.parallelDem();
    const bool domains = mode == "domains";
    Info<< "Parallel: " << Pstream::nProcs() << " ranks; the gas on the"
        << " decomposed mesh (" << mesh.nCells() << " cells on the master),"
        << (
               domains
             ? " the DEM divided among the ranks (simulation.parallel domains:"
               " each advances the particles of its box; the whole state is"
               " gathered on every rank after each outer step)"
             : mode == "auto"
             ? " the DEM divided among the ranks from the outer step with "
             + std::to_string(demDict.parallelFrom())
             + " mobile particles per rank on, else on every rank"
               " (simulation.parallel auto)"
             : " the DEM on every rank (simulation.parallel replicated: the"
               " same state on each)"
           ).c_str()
        << "; the master writes the DEM outputs into the case, as a serial"
        << " run" << nl;
    if (domains)
    {
        demDomainsPtr.reset(new demDomains());
    }
    else if (mode == "auto")
    {
        demDomainsPtr.reset
        (
            new demDomains(demDict.parallelFrom())
        );
    }
}
Info<< endl;

// Wall-clock seconds spent in DEM steps of the time loop (for the ETA)
double demWallTotal = 0;

// The gas (gas on), set up by createGas.H
autoPtr<gasPhase> gas;
