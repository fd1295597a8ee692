#pragma once
/// Profiles of the hold-up of a group in a vertical column: the particles
/// at rest and moving in slabs along the height and in annuli along the
/// radius, and the volume the bed's spheres fill in each of them (the
/// bed's void per bin).

#include "demLib/System.hpp"

#include <vector>

namespace dem
{

/// The bins of a bed zBottom <= z <= zTop in a column of the given radius
/// about the vertical axis through (axisX, axisY): heightBins slabs of
/// equal height over the bed, each the whole section; radialBins annuli of
/// equal width over 0 <= r <= radius, each the whole bed height.
struct HoldUpBins
{
    double zBottom = 0;
    double zTop = 0;
    int heightBins = 0;
    double axisX = 0;
    double axisY = 0;
    double radius = 0;
    int radialBins = 0;

    double binHeight() const { return (zTop - zBottom) / heightBins; }
    double binWidth() const { return radius / radialBins; }
    /// The height bin of z, -1 outside zBottom <= z <= zTop (zTop in the
    /// last bin, as the bed of sampleHoldUp includes both faces)
    int heightBin(double z) const;
    /// The radial bin of a distance r from the axis, -1 beyond radius
    int radialBin(double r) const;
    double heightBinVolume() const;      ///< m3, every slab alike
    double radialBinVolume(int k) const; ///< m3, the annulus k
    double distanceFromAxis(const Vec3& x) const;
};

/// The particles of one bin, at rest (speed below staticSpeed) and moving:
/// counts, masses (kg) and their own volumes (m3).
struct HoldUpBin
{
    long atRest = 0;
    long moving = 0;
    double massAtRest = 0;
    double massMoving = 0;
    double volumeAtRest = 0;
    double volumeMoving = 0;
};

struct HoldUpProfile
{
    std::vector<HoldUpBin> height; ///< heightBins slabs, bottom first
    std::vector<HoldUpBin> radial; ///< radialBins annuli, axis first
};

/// The particles of group in the bed (zBottom <= z <= zTop, as
/// sampleHoldUp) by the bin of their centre: the height bins together hold
/// every one of them; the radial bins those within radius of the axis
/// (every one in a column of that radius).
HoldUpProfile sampleHoldUpProfile(const Particles& p, int group, const HoldUpBins& bins, double staticSpeed);

/// The volume of the spheres of group inside each bin (m3), the parts of a
/// sphere that straddles a face of a bin counted in each (dem::solidVolume
/// of PercolationStats.hpp, bin by bin); none (zeros) without a radius.
struct BinVolumes
{
    std::vector<double> height;
    std::vector<double> radial;
};

BinVolumes sphereVolumeInBins(const Particles& p, int group, const HoldUpBins& bins);

} // namespace dem
