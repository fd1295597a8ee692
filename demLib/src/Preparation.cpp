// The preparation of a scene in stages (Preparation.hpp).
#include "demLib/Preparation.hpp"

#include "demLib/Error.hpp"
#include "demLib/System.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace dem
{

double settlingBudget(const std::vector<PreparationStage>& stages)
{
    double budget = 0;
    for (const PreparationStage& stage : stages)
    {
        budget += stage.settle.enabled ? stage.settle.maxTime : 0;
    }
    return budget;
}

InsertionParams placedInsertion(const System& s, const PreparationStage& stage, double& regionTop)
{
    InsertionParams ins = stage.insertion;
    regionTop = 0;
    if (stage.regionAboveGroup.empty())
    {
        return ins;
    }
    // the region's z coordinates are heights above the group's top surface
    // (max z + r) plus the gap
    const int g = s.groupIndex(stage.regionAboveGroup);
    if (g < 0)
    {
        throw ParameterError("insertion.region.aboveGroup", "unknown group '" + stage.regionAboveGroup + "'");
    }
    const Particles& p = s.particles();
    const double none = std::numeric_limits<double>::lowest();
    double top = none;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.group[i] == g)
        {
            top = std::max(top, p.x[i].z() + p.radius[i]);
        }
    }
    if (top == none)
    {
        throw ParameterError("insertion.region.aboveGroup",
            stage.regionAboveGroup + ": the group has no particles at this stage (insert it in an earlier stage)");
    }
    const double base = top + stage.regionGap;
    ins.region.centre.z() += base;
    ins.region.boxMin.z() += base;
    ins.region.boxMax.z() += base;
    regionTop = top;
    return ins;
}

double settlingTimeStep(
    const System& s, const SettleParams& settle, const SimulationParams& simulation, double runTimeStep)
{
    // A derived time step follows the particles present: a packing settles
    // with its own step, not with that of fines to come (settle's
    // rayleighFraction, when given, also with a given timeStep: the same
    // packing whatever the run's step)
    if (!(simulation.timeStep > 0) || settle.rayleighFraction > 0)
    {
        const double fraction = settle.rayleighFraction > 0 ? settle.rayleighFraction : simulation.rayleighFraction;
        return std::max(runTimeStep, fraction * s.rayleighTimeMin());
    }
    return runTimeStep;
}

SettleReport settleStage(System& s, const PreparationStage& stage, double settleTimeStep, double runTimeStep,
    const std::function<void(const SettleProgress&)>& progress, double progressSeconds)
{
    SettleReport r;
    s.setTimeStep(settleTimeStep);
    const double t0 = s.time();
    const long steps0 = s.stepCount();
    const auto wall0 = std::chrono::steady_clock::now();
    double lastReport = 0;
    const auto afterCheck = [&](double kineticEnergy) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        if (!progress || wall - lastReport < progressSeconds)
        {
            return;
        }
        lastReport = wall;
        progress(SettleProgress{s.time() - t0, kineticEnergy, s.stepCount() - steps0, wall});
    };
    r.settled = s.settle(stage.settle.threshold, stage.settle.maxTime, stage.settle.checkInterval, afterCheck);
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    r.steps = s.stepCount() - steps0;
    r.time = s.time() - t0;
    r.kineticEnergy = s.kineticEnergy();
    r.mobile = s.count(-1);
    s.setTimeStep(runTimeStep);
    if (stage.settle.freeze)
    {
        s.setGroupFrozen(s.groupIndex(stage.insertion.group), true);
    }
    return r;
}

TrimReport trimStage(System& s, const PreparationStage& stage)
{
    const std::string& name = stage.trim.group.empty() ? stage.insertion.group : stage.trim.group;
    const int g = s.groupIndex(name);
    if (g < 0)
    {
        throw ParameterError("insertion.trim.group", "unknown group '" + name + "'");
    }
    const Particles& p = s.particles();
    std::vector<char> remove(p.size(), 0);
    TrimReport r;
    double top = std::numeric_limits<double>::lowest();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.group[i] != g)
        {
            continue;
        }
        if (p.x[i].z() > stage.trim.above)
        {
            remove[i] = 1;
            ++r.removed;
        }
        else
        {
            ++r.left;
            top = std::max(top, p.x[i].z() + p.radius[i]);
        }
    }
    s.removeParticles(remove);
    r.top = r.left > 0 ? top : 0;
    return r;
}

void prepare(System& s, const std::vector<PreparationStage>& stages, const SimulationParams& simulation,
    double runTimeStep, double releaseTime)
{
    s.setTimeStep(runTimeStep);
    s.setTime(releaseTime - settlingBudget(stages));
    for (const PreparationStage& stage : stages)
    {
        double regionTop = 0;
        s.insertRandom(placedInsertion(s, stage, regionTop));
        if (stage.settle.enabled)
        {
            settleStage(s, stage, settlingTimeStep(s, stage.settle, simulation, runTimeStep), runTimeStep);
        }
        if (stage.trim.enabled)
        {
            trimStage(s, stage);
        }
    }
    s.setTime(releaseTime);
}

} // namespace dem
