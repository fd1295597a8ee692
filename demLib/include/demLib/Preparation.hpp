// The preparation of a scene before the run, in stages: each inserts a
// group at random (in a region that may sit above a group inserted
// earlier), then optionally settles it at its own time step, freezes it and
// trims it to a height. The solver (createParticles.H), the tests and the
// benchmarks prepare their scenes with these functions, so that all of them
// follow one recipe.
#pragma once

#include "demLib/Params.hpp"

#include <functional>
#include <string>
#include <vector>

namespace dem
{

class System;

/// Optional settling after an insertion stage: step until the kinetic
/// energy per mobile particle falls below threshold, or maxTime elapses.
struct SettleParams
{
    bool enabled = false;
    double threshold = 0; ///< J per mobile particle
    double maxTime = 0;   ///< s
    long checkInterval = 1000;
    /// Derived step of the settling as a fraction of the Rayleigh time of
    /// the particles present (0: simulation.rayleighFraction). Lets the
    /// run's step change with the same packing.
    double rayleighFraction = 0;
    /// Then freeze the stage's group (held still, still collides): a
    /// settled packing the fines cannot move.
    bool freeze = false;
};

/// Optional trim after an insertion stage (after its settling): remove the
/// particles of a group whose centre is above a height. For a random
/// packing the centres are uniform in z near the cut, so the planar solid
/// fraction at the cut is half the bulk one: the bed's top is at the cut.
struct TrimParams
{
    bool enabled = false;
    std::string group; ///< the stage's group when empty
    double above = 0;  ///< m
};

struct PreparationStage
{
    InsertionParams insertion;
    SettleParams settle;
    TrimParams trim;
    /// The region placed relative to a group: its z coordinates are
    /// heights above the group's top surface (max z + r at the time of the
    /// stage) plus regionGap. Empty: absolute coordinates.
    std::string regionAboveGroup;
    double regionGap = 0; ///< m
};

/// The settling time of the stages summed (their maxTime): the preparation
/// clock starts that much before the release.
double settlingBudget(const std::vector<PreparationStage>& stages);

/// The insertion of a stage with its region placed (regionAboveGroup);
/// regionTop is that group's top surface (max z + r), m. Throws
/// ParameterError (insertion.region.aboveGroup) when the group has no
/// particles yet.
InsertionParams placedInsertion(const System& s, const PreparationStage& stage, double& regionTop);

/// The time step of a stage's settling: the run's step runTimeStep, or a
/// fraction of the Rayleigh time of the mobile particles present (a
/// derived step, or settle.rayleighFraction given), not below the run's.
/// simulation: the parameters as given (timeStep, rayleighFraction).
double settlingTimeStep(
    const System& s, const SettleParams& settle, const SimulationParams& simulation, double runTimeStep);

/// What a settling did.
struct SettleReport
{
    double time = 0; ///< s of DEM time
    long steps = 0;
    double wallSeconds = 0;
    bool settled = false;     ///< below the threshold within maxTime
    double kineticEnergy = 0; ///< of the mobile particles at the end, J
    std::size_t mobile = 0;   ///< mobile particles at the end (before the freezing)
};

/// How far a settling has gone, for a progress line: DEM time settled,
/// kinetic energy per mobile particle (J), steps, wall seconds.
struct SettleProgress
{
    double time = 0;
    double kineticEnergy = 0;
    long steps = 0;
    double wallSeconds = 0;
};

/// The settling of a stage at settleTimeStep, then the run's step
/// runTimeStep again, and the freezing of the stage's group if asked.
/// progress, if given, is called after a check (every checkInterval steps)
/// at most once every progressSeconds of wall time.
SettleReport settleStage(System& s, const PreparationStage& stage, double settleTimeStep, double runTimeStep,
    const std::function<void(const SettleProgress&)>& progress = {}, double progressSeconds = 10);

/// What a trim did.
struct TrimReport
{
    long removed = 0;
    long left = 0;
    double top = 0; ///< of those left (max z + r), m; meaningful when left > 0
};

/// The trim of a stage (its group unless trim.group is given).
TrimReport trimStage(System& s, const PreparationStage& stage);

/// The whole preparation, without a log: the clock set to releaseTime minus
/// the settling budget, each stage (insertion, settling, trim) in order,
/// the clock set to releaseTime. runTimeStep: the run's DEM step, set on s.
void prepare(System& s, const std::vector<PreparationStage>& stages, const SimulationParams& simulation,
    double runTimeStep, double releaseTime);

} // namespace dem
