#include "demLib/HoldUpProfile.hpp"

#include "demLib/PercolationStats.hpp"

#include <algorithm>
#include <cmath>

namespace dem
{

int HoldUpBins::heightBin(double z) const
{
    if (heightBins <= 0 || !(z >= zBottom) || !(z <= zTop))
    {
        return -1;
    }
    const int k = int((z - zBottom) / binHeight());
    return std::min(k, heightBins - 1);
}

int HoldUpBins::radialBin(double r) const
{
    if (radialBins <= 0 || !(r >= 0) || !(r <= radius))
    {
        return -1;
    }
    const int k = int(r / binWidth());
    return std::min(k, radialBins - 1);
}

double HoldUpBins::heightBinVolume() const
{
    return M_PI * radius * radius * binHeight();
}

double HoldUpBins::radialBinVolume(int k) const
{
    const double r0 = k * binWidth();
    const double r1 = (k + 1) * binWidth();
    return M_PI * (r1 * r1 - r0 * r0) * (zTop - zBottom);
}

double HoldUpBins::distanceFromAxis(const Vec3& x) const
{
    return std::hypot(x.x() - axisX, x.y() - axisY);
}

HoldUpProfile sampleHoldUpProfile(const Particles& p, int group, const HoldUpBins& bins, double staticSpeed)
{
    HoldUpProfile prof;
    prof.height.resize(std::size_t(std::max(bins.heightBins, 0)));
    prof.radial.resize(std::size_t(std::max(bins.radialBins, 0)));
    const auto add = [&](HoldUpBin& b, bool atRest, double m, double vol)
    {
        if (atRest)
        {
            ++b.atRest;
            b.massAtRest += m;
            b.volumeAtRest += vol;
        }
        else
        {
            ++b.moving;
            b.massMoving += m;
            b.volumeMoving += vol;
        }
    };
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.group[i] != group)
        {
            continue;
        }
        const int kz = bins.heightBin(p.x[i].z());
        if (kz < 0)
        {
            continue;
        }
        const bool atRest = p.v[i].norm() < staticSpeed;
        const double a = p.radius[i];
        const double vol = 4.0 / 3.0 * M_PI * a * a * a;
        add(prof.height[std::size_t(kz)], atRest, p.mass[i], vol);
        const int kr = bins.radialBin(bins.distanceFromAxis(p.x[i]));
        if (kr >= 0)
        {
            add(prof.radial[std::size_t(kr)], atRest, p.mass[i], vol);
        }
    }
    return prof;
}

BinVolumes sphereVolumeInBins(const Particles& p, int group, const HoldUpBins& bins)
{
    BinVolumes v;
    v.height.assign(std::size_t(std::max(bins.heightBins, 0)), 0.0);
    v.radial.assign(std::size_t(std::max(bins.radialBins, 0)), 0.0);
    if (!(bins.radius > 0))
    {
        return v;
    }
    const Vec3 axis(bins.axisX, bins.axisY, 0);
    for (int k = 0; k < bins.heightBins; ++k)
    {
        const double z0 = bins.zBottom + k * bins.binHeight();
        const double z1 = (k + 1 == bins.heightBins) ? bins.zTop : z0 + bins.binHeight();
        v.height[std::size_t(k)] = solidVolume(p, group, axis, 0, bins.radius, z0, z1);
    }
    for (int k = 0; k < bins.radialBins; ++k)
    {
        const double r1 = (k + 1 == bins.radialBins) ? bins.radius : (k + 1) * bins.binWidth();
        v.radial[std::size_t(k)] = solidVolume(p, group, axis, k * bins.binWidth(), r1, bins.zBottom, bins.zTop);
    }
    return v;
}

} // namespace dem
