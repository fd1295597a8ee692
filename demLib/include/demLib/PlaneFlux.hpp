#pragma once
/// The particles of a group crossing horizontal planes, counted by id from
/// their heights at successive updates.

#include "demLib/System.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace dem
{

/// Crossings of the planes z = h of a list, by the particles tracked: a
/// particle above a plane (z >= h) at one update and below it (z < h) at
/// the next has crossed it downwards once, the other way upwards once; a
/// particle that left through the exit plane between two updates ends at
/// the position of its exit. Between two updates only a particle's net
/// crossing of each plane is seen (down and back up counts for none; down,
/// up and down again for one down): the net downward count and mass
/// through a plane (down - up) are exact whatever the spacing of the
/// updates, since they telescope to the particles above the plane at the
/// first update less those above it at the last; the gross counts (down,
/// up) are lower bounds of the true ones.
class PlaneCrossings
{
public:
    struct Plane
    {
        double height = 0;
        long down = 0;
        long up = 0;
        double massDown = 0; ///< kg
        double massUp = 0;   ///< kg
        double netMassDown() const { return massDown - massUp; }
        long netDown() const { return down - up; }
    };

    explicit PlaneCrossings(std::vector<double> heights);

    /// Track a particle from height z (at the start, or when it is fed)
    void track(std::int64_t id, double z, double mass);
    /// Track every particle of group present
    void trackGroup(const Particles& p, int group);
    /// The crossings since the last update: the group's particles present
    /// at their heights now, those of exits[firstExit, end) at the height
    /// of their exit (then no longer tracked). A particle of the group not
    /// tracked before is tracked from where it is; one tracked but neither
    /// present nor exited (removed otherwise) is dropped without a crossing.
    void update(const Particles& p, int group, const std::vector<ExitEvent>& exits, std::size_t firstExit);
    /// The counts and masses since construction or the last clearCounts
    const std::vector<Plane>& planes() const { return planes_; }
    void clearCounts();
    std::size_t tracked() const { return tracked_.size(); }

private:
    struct Tracked
    {
        double z;
        double mass;
        std::uint64_t seen; ///< the update that last saw it
    };
    void cross(double zFrom, double zTo, double mass);

    std::vector<Plane> planes_;
    std::unordered_map<std::int64_t, Tracked> tracked_;
    std::uint64_t update_ = 0;
};

} // namespace dem
