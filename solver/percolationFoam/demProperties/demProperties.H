/*---------------------------------------------------------------------------*\
Class
    Foam::demProperties

Description
    The case's constant/demProperties, read once and checked: fills demLib's
    parameter structs (dem::SimulationParams, MaterialParams, GroupParams,
    WallParams, ExitParams, InsertionParams). A missing or unknown keyword, an
    unknown name or a value out of range is answered with a FatalIOError that
    names the file, the line, the keyword and what is valid, before any DEM
    step is taken. demProperties.example lists every keyword.

    Keywords starting with '_' are ignored at every level, so that helper
    variables for $macro expansion can live in the file.

SourceFiles
    demProperties.C

\*---------------------------------------------------------------------------*/

#ifndef demProperties_H
#define demProperties_H

#include "demLib/DragLaws.hpp"
#include "demLib/Error.hpp"
#include "demLib/Params.hpp"
#include "demLib/Preparation.hpp"

#include "IOdictionary.H"
#include "polyBoundaryMesh.H"
#include "Time.H"
#include "wordList.H"

#include <vector>

namespace dem
{
class System;
}

namespace Foam
{

namespace demPropertiesReader
{
class checkedDict;
}

//- The stages of the initial insertion (insertion, optional settling,
//- freezing and trim), demLib's (demLib/include/demLib/Preparation.hpp).
using demSettleParams = dem::SettleParams;
using demTrimParams = dem::TrimParams;
using demInsertionStage = dem::PreparationStage;

//- End condition of the run (stopWhen): besides endTime, the run ends when
//- no particle of group groupEmpty is left, or (noExitFor > 0) when none of
//- them has left for noExitFor seconds since the last one did (those left
//- are trapped in the bed). Empty groupEmpty: endTime only.
struct demStopParams
{
    word groupEmpty;
    scalar noExitFor = 0;     // s; 0: off
};

//- In-run percolation statistics (percolationStatistics): written to
//- postProcessing/percolation/<startTime>/ (utilities/README.md).
struct demPercolationStatsParams
{
    bool enabled = false;
    word group;               // the percolating particles
    word packing;             // the bed
    scalar interval = 0;      // s, a multiple of controlDict deltaT
    label tracer = 0;         // index in the group (ordered by id)
    label radialBins = 0;     // annuli of the porosity profile; 0: 4 per D
    word column;              // the column's cylinder wall (vertical)
    scalar bedBottom = 0;     // m (given, or the exit plane's height)
    label stepsPerSample = 1; // outer (controlDict) steps per sample
    //- Positions of every particle of the group (trajectories.dat), s; a
    //- multiple of interval; 0: not written. Default 4 x interval
    scalar trajectoryInterval = 0;
    label stepsPerTrajectory = 0; // outer steps per frame; 0: not written
};

//- The gas (gas on; gasCoeffs { ... }): volume-averaged incompressible
//- Navier-Stokes coupled to the particles (gasPhase).
struct demGasParams
{
    bool enabled = false;
    dem::DragLaw dragLaw = dem::DragLaw::gidaspow;
    word dragLawName = "Gidaspow";
    //- Groups with a law of their own (groupDragLaws { fines singleSphere; })
    struct groupDragLaw
    {
        word group;
        dem::DragLaw law = dem::DragLaw::gidaspow;
        word lawName;
    };
    std::vector<groupDragLaw> groupDragLaws;
    dem::GasProperties properties;   // density kg/m3, dynamic viscosity Pa s
    //- DEM steps per gas step (the drag is held across them); 0: derived
    //- as with the gas off
    label couplingInterval = 0;
    //- Satellite points per particle: an n^3 lattice over the sphere
    label divisions = 5;
    //- Lower bound of the gas volume fraction (reported when it acts)
    scalar minVoidFraction = 0.1;
    //- Patches between which the pressure drop is written
    word inletPatch = "bottom";
    word outletPatch = "top";
};


//- A continuous feed during the run (feed { ... }): particles of a group
//- added in a region at a rate, without overlap, before each outer step
//- the ones due by its end (dem::feedCount: a function of the time, so a
//- restart feeds what the uninterrupted run does)
struct demFeedParams
{
    bool enabled = false;
    //- group, region, seed (of the first step; each step its own),
    //- velocity, maxAttemptsPerParticle (count unused)
    dem::InsertionParams insertion;
    scalar rate = 0;          // particles per second
    scalar from = 0;          // s (run time)
    scalar until = GREAT;     // s
};

//- Hold-up statistics (holdUp { ... }): the particles of a group in the bed
//- at rest and moving, and the steady state of the feed and the outflow,
//- written to postProcessing/holdUp/<startTime>/holdUp.dat; their profiles
//- along the height and the radius, the fluxes through horizontal planes
//- and the residence times of the fed particles that left
struct demHoldUpParams
{
    bool enabled = false;
    word group;               // default: the feed's group
    scalar zBottom = 0;       // m, the bed's extent along z
    scalar zTop = 0;
    word column;              // a cylinder wall: the bed's section (optional)
    scalar staticSpeed = 0.01; // m/s: slower is at rest
    scalar interval = 0;      // s, a multiple of controlDict deltaT
    label stepsPerSample = 1;
    scalar window = 0;        // s: the steady-state window; 0: off
    scalar tolerance = 0.05;  // |out rate - feed rate| / feed rate

    // Profiles, plane fluxes and residence times (holdUpStatistics)
    label heightBins = 10;    // slabs over the bed, >= 1
    label radialBins = 4;     // annuli over the column's radius (with column)
    word packing;             // the bed's group: its void by bin (optional)
    std::vector<scalar> fluxPlanes;        // m; default zTop, middle, zBottom
    std::vector<scalar> residenceQuantiles{0.1, 0.5, 0.9};
};


class demProperties
:
    public IOdictionary
{
public:

    //- simulation.parallel auto divides the DEM among the ranks from this
    //- many mobile particles per rank on (below, the messages of every step
    //- cost more than the rank's share of the DEM saves: docs/parallel.md)
    static constexpr long demParallelDomainsFrom = 1000;

    //- The most OpenMP threads simulation.threads may ask for (more would
    //- only exhaust the memory of the thread stacks)
    static constexpr label maxThreads = 1024;

private:

    // Private data

        dem::SimulationParams simulation_;

        //- The DEM of a parallel run: auto | domains | replicated
        word parallel_;
        label parallelFrom_ = label(demParallelDomainsFrom);
        std::vector<dem::MaterialParams> materials_;
        std::vector<dem::GroupParams> groups_;
        std::vector<dem::WallParams> walls_;
        dem::ExitParams exit_;
        std::vector<demInsertionStage> insertion_;
        demStopParams stop_;
        demPercolationStatsParams percolationStats_;
        demFeedParams feed_;
        demHoldUpParams holdUp_;

        //- The insertion stages as read, for messages
        List<dictionary> insertionDicts_;

        //- Initial particles from a text file; empty: none
        fileName particlesFile_;

        //- Gas coupling mode: on | off
        word gas_;

        //- gasCoeffs (checked when present, used with gas on)
        demGasParams gasParams_;

        //- Signals that stop the run after its current outer step, with
        //- the full state written (names as in demSignalNames)
        wordList stopOnSignals_;


    // Private Member Functions

        void readSimulation(const dictionary& dict);
        void readMaterials(const dictionary& dict);
        void readGroups(const dictionary& dict);
        void readWalls(const dictionary& dict);
        void readExit(const dictionary& dict);
        void readInsertion(const entry& listEntry);
        void readStopWhen(const dictionary& dict);
        void readGas(const dictionary& dict);
        void readPercolationStatistics
        (
            const dictionary& dict,
            scalar outerDeltaT
        );
        //- An insertion or feed region (box or cylinder; extraKeywords
        //- also valid in it; what: "insertion" or "feed", for messages)
        void readRegion
        (
            const demPropertiesReader::checkedDict& r,
            const word& defaultShape,
            const wordList& extraKeywords,
            const std::string& what,
            dem::InsertionRegion& region
        ) const;
        void readFeed(const dictionary& dict);
        void readHoldUp(const dictionary& dict, scalar outerDeltaT);

        //- Check what needs the particles of earlier insertion stages
        //- (region.aboveGroup, percolationStatistics.tracer)
        void checkStageGroups() const;

        wordList materialNames() const;
        wordList groupNames() const;


public:

    //- Read constant/demProperties of the case
    explicit demProperties(const Time& runTime);


    // Access

        const dem::SimulationParams& simulation() const { return simulation_; }

        //- The DEM of a parallel run: "domains" (divided among the ranks),
        //- "replicated" (every rank advances every particle) or "auto"
        //- (domains from parallelFrom() mobile particles per rank on)
        const word& parallelDem() const { return parallel_; }
        //- simulation.parallelFrom: the mobile particles per rank from
        //- which auto divides the DEM (default demParallelDomainsFrom)
        label parallelFrom() const { return parallelFrom_; }
        const std::vector<dem::MaterialParams>& materials() const
        {
            return materials_;
        }
        const std::vector<dem::GroupParams>& groups() const { return groups_; }
        const std::vector<dem::WallParams>& walls() const { return walls_; }
        const dem::ExitParams& exitParams() const { return exit_; }
        const std::vector<demInsertionStage>& insertion() const
        {
            return insertion_;
        }
        //- The dictionary of insertion stage i, as read (for messages)
        const dictionary& insertionDict(label i) const
        {
            return insertionDicts_[i];
        }
        const fileName& particlesFile() const { return particlesFile_; }
        const word& gas() const { return gas_; }
        const demGasParams& gasParams() const { return gasParams_; }
        const demStopParams& stopWhen() const { return stop_; }
        const wordList& stopOnSignals() const { return stopOnSignals_; }
        const demPercolationStatsParams& percolationStatistics() const
        {
            return percolationStats_;
        }
        const demFeedParams& feed() const { return feed_; }
        const demHoldUpParams& holdUp() const { return holdUp_; }


    // Reporting

        //- Re-report a dem::ParameterError as a FatalIOError on the entry
        //- its keyword names (e.g. "materials.glass.youngModulus"); for
        //- "insertion.*" keywords, in the dictionary of insertion stage
        //- stagei
        void fatal(const dem::ParameterError& err, label stagei = -1) const;


    // Checks against the mesh

        //- gasCoeffs.inletPatch and outletPatch (with gas on) must be
        //- patches of the mesh
        void checkPatches(const polyBoundaryMesh& patches) const;


    // Particles

        //- Add the particles of particlesFile to the system; returns the
        //- number added. One particle per line:
        //  id group diameter x y z vx vy vz wx wy wz; '#' starts a comment.
        label addParticlesFromFile(dem::System& system) const;
};


// * * * * * * * * * * * * * * * Helpers  * * * * * * * * * * * * * * * * * //

//- OpenFOAM vector to demLib vector
dem::Vec3 toDem(const vector& v);

//- demLib vector to OpenFOAM vector
vector toFoam(const dem::Vec3& v);


} // End namespace Foam

#endif

// ************************************************************************* //
