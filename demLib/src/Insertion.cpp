// dem::System: random insertion of a group without overlap.
#include "demLib/System.hpp"

#include "NeighbourList.hpp"
#include "Text.hpp"
#include "demLib/Error.hpp"

#include <algorithm>
#include <cmath>
#include <omp.h>
#include <array>
#include <cstdint>
#include <map>
#include <string>

namespace dem
{

namespace
{

/// Deterministic uniform random numbers in [0, 1) (splitmix64).
class Random
{
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    double uniform()
    {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        z ^= z >> 31;
        return double(z >> 11) * (1.0 / 9007199254740992.0);
    }

private:
    std::uint64_t state_;
};

} // namespace

using detail::fmt;
using detail::joinNames;

long System::insertRandom(const InsertionParams& ip)
{
    const int g = groupIndex(ip.group);
    if (g < 0)
    {
        std::vector<std::string> names;
        for (const auto& gr : groups_)
        {
            names.push_back(gr.name);
        }
        throw ParameterError("insertion.group", "unknown group '" + ip.group + "'; valid: " + joinNames(names));
    }
    if (ip.count < 0)
    {
        throw ParameterError("insertion.count", "must be >= 0");
    }
    const InsertionRegion& reg = ip.region;
    if (reg.shape == InsertionRegion::Shape::cylinder && !(reg.radius > 0 && reg.height >= 0))
    {
        throw ParameterError("insertion.region.radius", "cylinder region needs radius > 0 and height >= 0");
    }
    if (reg.shape == InsertionRegion::Shape::box && !(reg.boxMin.array() <= reg.boxMax.array()).all())
    {
        throw ParameterError("insertion.region.boxMin", "must be below boxMax");
    }
    Random rng(ip.seed);

    // Hash grid of existing particles for the overlap test.
    double rMax = 0;
    for (double r : p_.radius)
    {
        rMax = std::max(rMax, r);
    }
    const GroupParams& grp = groups_[std::size_t(g)];
    const double dNewMax = (grp.diameterMin != 0 || grp.diameterMax != 0) ? grp.diameterMax : grp.diameter;
    rMax = std::max(rMax, 0.5 * dNewMax);
    const double h = 2 * rMax;
    auto key = [&](const Vec3& x)
    {
        const std::int64_t cx = std::int64_t(std::floor(x.x() / h));
        const std::int64_t cy = std::int64_t(std::floor(x.y() / h));
        const std::int64_t cz = std::int64_t(std::floor(x.z() / h));
        return std::array<std::int64_t, 3>{cx, cy, cz};
    };
    // Only the particles that can touch a place in the region (every
    // candidate centre lies in the region's bounding box): a feed into a
    // bed of 10^5 spheres looks at those near the feed
    Vec3 regionLo, regionHi;
    if (reg.shape == InsertionRegion::Shape::cylinder)
    {
        regionLo = reg.centre - Vec3(reg.radius, reg.radius, 0);
        regionHi = reg.centre + Vec3(reg.radius, reg.radius, reg.height);
    }
    else
    {
        regionLo = reg.boxMin;
        regionHi = reg.boxMax;
    }
    const double rNewMax = 0.5 * dNewMax;
    std::map<std::array<std::int64_t, 3>, std::vector<std::size_t>> cells;
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        const Vec3 below = (regionLo - p_.x[i]).cwiseMax(0.0);
        const Vec3 above = (p_.x[i] - regionHi).cwiseMax(0.0);
        const double reach = rNewMax + p_.radius[i];
        if ((below + above).squaredNorm() < reach * reach * (1 + 1e-9))
        {
            cells[key(p_.x[i])].push_back(i);
        }
    }
    auto overlaps = [&](const Vec3& x, double r)
    {
        const auto c = key(x);
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                for (std::int64_t dz = -1; dz <= 1; ++dz)
                {
                    const auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
                    if (it == cells.end())
                    {
                        continue;
                    }
                    for (std::size_t j : it->second)
                    {
                        const double rs = r + p_.radius[j];
                        if ((p_.x[j] - x).squaredNorm() < rs * rs)
                        {
                            return true;
                        }
                    }
                }
        return false;
    };

    long inserted = 0;
    for (long k = 0; k < ip.count; ++k)
    {
        const double d = groupDiameter(g, rng.uniform());
        const double r = 0.5 * d;
        bool placed = false;
        for (long a = 0; a < ip.maxAttemptsPerParticle && !placed; ++a)
        {
            Vec3 x;
            if (reg.shape == InsertionRegion::Shape::cylinder)
            {
                const double rr = reg.radius - r;
                if (rr < 0)
                {
                    throw ParameterError("insertion.region.radius", "smaller than the particle radius");
                }
                double px, py;
                do
                {
                    px = (2 * rng.uniform() - 1) * rr;
                    py = (2 * rng.uniform() - 1) * rr;
                } while (px * px + py * py > rr * rr);
                const double pz = reg.height > 2 * r ? r + rng.uniform() * (reg.height - 2 * r) : 0.5 * reg.height;
                x = reg.centre + Vec3(px, py, pz);
            }
            else
            {
                Vec3 lo = reg.boxMin + Vec3::Constant(r);
                Vec3 hi = reg.boxMax - Vec3::Constant(r);
                for (int c = 0; c < 3; ++c)
                {
                    if (hi[c] < lo[c])
                    {
                        lo[c] = hi[c] = 0.5 * (reg.boxMin[c] + reg.boxMax[c]);
                    }
                    x[c] = lo[c] + rng.uniform() * (hi[c] - lo[c]);
                }
            }
            if (!overlaps(x, r))
            {
                addParticle(g, d, x, ip.velocity);
                cells[key(x)].push_back(p_.size() - 1);
                placed = true;
                ++inserted;
            }
        }
        if (!placed)
        {
            throw SimulationError("insertion of group '" + ip.group + "': could place only " + std::to_string(inserted)
                                  + " of " + std::to_string(ip.count)
                                  + " particles without overlap in the region after "
                                  + std::to_string(ip.maxAttemptsPerParticle)
                                  + " attempts per particle; make the region larger or insert fewer");
        }
    }
    return inserted;
}

} // namespace dem
