#include "demLib/PlaneFlux.hpp"

namespace dem
{

PlaneCrossings::PlaneCrossings(std::vector<double> heights)
{
    planes_.resize(heights.size());
    for (std::size_t k = 0; k < heights.size(); ++k)
    {
        planes_[k].height = heights[k];
    }
}

void PlaneCrossings::track(std::int64_t id, double z, double mass)
{
    tracked_[id] = Tracked{z, mass, update_};
}

void PlaneCrossings::trackGroup(const Particles& p, int group)
{
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.group[i] == group)
        {
            track(p.id[i], p.x[i].z(), p.mass[i]);
        }
    }
}

void PlaneCrossings::cross(double zFrom, double zTo, double mass)
{
    for (Plane& pl : planes_)
    {
        const bool wasAbove = zFrom >= pl.height;
        const bool isAbove = zTo >= pl.height;
        if (wasAbove && !isAbove)
        {
            ++pl.down;
            pl.massDown += mass;
        }
        else if (!wasAbove && isAbove)
        {
            ++pl.up;
            pl.massUp += mass;
        }
    }
}

void PlaneCrossings::update(const Particles& p, int group, const std::vector<ExitEvent>& exits, std::size_t firstExit)
{
    ++update_;
    std::size_t present = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.group[i] != group)
        {
            continue;
        }
        ++present;
        const double z = p.x[i].z();
        const auto it = tracked_.find(p.id[i]);
        if (it == tracked_.end())
        {
            tracked_.emplace(p.id[i], Tracked{z, p.mass[i], update_});
            continue;
        }
        cross(it->second.z, z, it->second.mass);
        it->second.z = z;
        it->second.seen = update_;
    }
    for (std::size_t e = firstExit; e < exits.size(); ++e)
    {
        const auto it = tracked_.find(exits[e].id);
        if (exits[e].group != group || it == tracked_.end())
        {
            continue;
        }
        cross(it->second.z, exits[e].position.z(), it->second.mass);
        tracked_.erase(it);
    }
    if (tracked_.size() != present)
    {
        for (auto it = tracked_.begin(); it != tracked_.end();)
        {
            it = (it->second.seen == update_) ? std::next(it) : tracked_.erase(it);
        }
    }
}

void PlaneCrossings::clearCounts()
{
    for (Plane& pl : planes_)
    {
        const double h = pl.height;
        pl = Plane();
        pl.height = h;
    }
}

} // namespace dem
