// Porosity of a packing (dem::bedPorosity and its geometry) against values
// derived outside the code: closed-form volumes of spheres cut by planes and
// coaxial cylinders, the lens area of two circles, the solid fraction of
// regular arrangements (simple cubic pi/6, a string of spheres in its
// circumscribed cylinder 2/3), a direct polar-coordinate integration, and
// the published form of the Benyahia-O'Neill correlation.
#include "demLib/Error.hpp"
#include "demLib/PercolationStats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

namespace
{

using dem::Vec3;

constexpr double pi = M_PI;

double sphereVolume(double s)
{
    return 4.0 / 3.0 * pi * s * s * s;
}

/// Particle arrays with one group of spheres at the given centres.
dem::Particles spheres(const std::vector<Vec3>& centres, double radius, int group = 0)
{
    dem::Particles p;
    for (std::size_t i = 0; i < centres.size(); ++i)
    {
        p.id.push_back(std::int64_t(i));
        p.group.push_back(group);
        p.radius.push_back(radius);
        p.x.push_back(centres[i]);
        p.v.push_back(Vec3::Zero());
    }
    return p;
}

/// Simple cubic lattice of spheres of diameter D (touching), centres at
/// ((i + 1/2) D, (j + 1/2) D, (k + 1/2) D) shifted by offset, for all sites
/// whose sphere lies wholly inside r < R, and nz layers.
std::vector<Vec3> cubicLatticeInColumn(double D, double R, int nz, const Vec3& offset)
{
    std::vector<Vec3> c;
    const int n = int(std::ceil(R / D)) + 1;
    for (int k = 0; k < nz; ++k)
    {
        for (int i = -n; i <= n; ++i)
        {
            for (int j = -n; j <= n; ++j)
            {
                const Vec3 x = offset + Vec3((i + 0.5) * D, (j + 0.5) * D, (k + 0.5) * D);
                if (std::hypot(x.x(), x.y()) + 0.5 * D <= R)
                {
                    c.push_back(x);
                }
            }
        }
    }
    return c;
}

} // namespace

TEST(PercolationStatsPorosity, lensAreaOfTwoCirclesMatchesGeometry)
{
    const double R = 2.0;
    // Inside, apart, containing.
    EXPECT_DOUBLE_EQ(dem::circleInDiskArea(0.5, 1.0, R), pi * 0.25);
    EXPECT_DOUBLE_EQ(dem::circleInDiskArea(0.5, 2.6, R), 0.0);
    EXPECT_DOUBLE_EQ(dem::circleInDiskArea(5.0, 1.0, R), pi * R * R);
    // Two equal circles whose centres are one radius apart:
    // A = R^2 (2 pi / 3 - sqrt(3) / 2).
    EXPECT_NEAR(dem::circleInDiskArea(R, R, R), R * R * (2 * pi / 3 - std::sqrt(3.0) / 2), 1e-12);
    // A circle centred on the rim of a much larger disk covers nearly half
    // of itself: half, less a fraction of order a/R.
    EXPECT_NEAR(dem::circleInDiskArea(1e-3, 1e3, 1e3) / (pi * 1e-6), 0.5, 1e-5);
}

TEST(PercolationStatsPorosity, thinLensOfTwoCirclesMatchesTheSegmentFormula)
{
    // Two circles that barely overlap (half-angles 0.045 and 0.032 rad): the
    // lens is two circular segments r^2 (t - sin t cos t), t = acos(d / r),
    // d the distance of each centre to the common chord. Evaluated here in
    // long double (the cancellation in t - sin t cos t costs a factor 1e3 of
    // its 1e-19 precision); the code's own form must agree to 1e-10.
    for (const auto& [a, R, rho] : {std::tuple{1.0, 1.0, 1.998}, std::tuple{0.5, 1.0, 1.4995}})
    {
        const long double la = a, lR = R, lrho = rho;
        const long double da = (lrho * lrho - lR * lR + la * la) / (2 * lrho);
        const long double dR = lrho - da;
        const auto segment = [](long double r, long double d)
        {
            const long double t = std::acos(d / r);
            return r * r * (t - std::sin(t) * std::cos(t));
        };
        const double expected = double(segment(la, da) + segment(lR, dR));
        EXPECT_NEAR(dem::circleInDiskArea(a, rho, R) / expected, 1.0, 1e-10) << "a " << a << ", rho " << rho;
    }
}

TEST(PercolationStatsPorosity, sphereCutByPlanesIsTheSphericalCap)
{
    const double s = 0.7;
    const Vec3 c(0.1, -0.2, 3.0);
    // Whole sphere, and the cap of height h: pi h^2 (3 s - h) / 3.
    EXPECT_NEAR(dem::sphereVolumeInCylinder(c, s, Vec3::Zero(), 10, -10, 10), sphereVolume(s), 1e-14);
    const double h = 0.25;
    EXPECT_NEAR(
        dem::sphereVolumeInCylinder(c, s, Vec3::Zero(), 10, c.z() + s - h, 10), pi * h * h * (3 * s - h) / 3, 1e-14);
    EXPECT_NEAR(dem::sphereVolumeInCylinder(c, s, Vec3::Zero(), 10, -10, c.z()), 0.5 * sphereVolume(s), 1e-14);
}

TEST(PercolationStatsPorosity, coaxialCylinderCutsTheSphereExactly)
{
    // Sphere radius s on the axis of a cylinder of radius R < s: the part
    // outside is int_R^s 2 pi r 2 sqrt(s^2 - r^2) dr = (4 pi / 3)(s^2 - R^2)^(3/2).
    const double s = 1.0;
    for (const double R : {0.1, 0.5, 0.9, 0.999})
    {
        const double expected = 4 * pi / 3 * (std::pow(s, 3) - std::pow(s * s - R * R, 1.5));
        EXPECT_NEAR(
            dem::sphereVolumeInCylinder(Vec3(2, 3, 0), s, Vec3(2, 3, 5), R, -2, 2), expected, 1e-9 * sphereVolume(s))
            << "R = " << R;
    }
}

TEST(PercolationStatsPorosity, offAxisSphereAgreesWithPolarIntegration)
{
    // A sphere straddling the wall r = R, cut also by a plane: against a
    // direct integration of the chord length over the disk in polar
    // coordinates (midpoint rule, 4000 x 4000; the rule's error on the
    // sqrt-shaped chord is below 1e-6 of the sphere volume).
    const double s = 0.5;
    const double R = 2.0;
    const Vec3 c(1.8, 0.3, 0.0);
    const double z1 = -0.2;
    const double rho = std::hypot(c.x(), c.y());
    const int nr = 4000;
    const int nPhi = 4000;
    double v = 0;
    const double rLo = rho - s;
    const double dr = (R - rLo) / nr;
    for (int i = 0; i < nr; ++i)
    {
        const double r = rLo + (i + 0.5) * dr;
        // The circle of radius r meets the sphere's shadow over |phi| < phiMax.
        const double cosMax = (r * r + rho * rho - s * s) / (2 * r * rho);
        if (cosMax >= 1)
        {
            continue;
        }
        const double phiMax = std::acos(std::max(-1.0, cosMax));
        const double dPhi = 2 * phiMax / nPhi;
        for (int j = 0; j < nPhi; ++j)
        {
            const double phi = -phiMax + (j + 0.5) * dPhi;
            const double q2 = r * r + rho * rho - 2 * r * rho * std::cos(phi);
            if (q2 < s * s)
            {
                const double half = std::sqrt(s * s - q2);
                // Chord from max(z1, -half) to +half.
                const double length = half - std::max(z1 - c.z(), -half);
                v += std::max(0.0, length) * r * dr * dPhi;
            }
        }
    }
    const double computed = dem::sphereVolumeInCylinder(c, s, Vec3::Zero(), R, z1, 5);
    EXPECT_NEAR(computed, v, 2e-6 * sphereVolume(s));
}

TEST(PercolationStatsPorosity, stringOfSpheresFillsTwoThirdsOfItsCylinder)
{
    // Touching spheres of radius s on the axis: per period 2 s the solid is
    // one sphere, 4/3 pi s^3, of the cylinder volume pi s^2 2 s: 2/3. Over a
    // slab of whole periods, and its radial profile: the annulus
    // [r1, r2] holds (4 pi / 3) [(s^2 - r1^2)^(3/2) - (s^2 - r2^2)^(3/2)] per sphere.
    const double s = 0.005;
    std::vector<Vec3> c;
    for (int k = 0; k < 20; ++k)
    {
        c.push_back(Vec3(0, 0, (2 * k + 1) * s));
    }
    const dem::Particles p = spheres(c, s);
    const double z1 = 4 * s;
    const double z2 = 30 * s; // 13 periods
    const double v = dem::solidVolume(p, 0, Vec3::Zero(), 0, s, z1, z2);
    EXPECT_NEAR(v / (pi * s * s * (z2 - z1)), 2.0 / 3.0, 1e-12);

    const double r1 = 0.3 * s;
    const double r2 = 0.8 * s;
    const double perSphere = 4 * pi / 3 * (std::pow(s * s - r1 * r1, 1.5) - std::pow(s * s - r2 * r2, 1.5));
    EXPECT_NEAR(dem::solidVolume(p, 0, Vec3::Zero(), r1, r2, 0, 40 * s), 20 * perSphere, 1e-9 * 20 * sphereVolume(s));
}

TEST(PercolationStatsPorosity, otherGroupsDoNotCount)
{
    dem::Particles p = spheres({Vec3(0, 0, 0), Vec3(0, 0, 1)}, 0.25);
    p.group[1] = 1;
    EXPECT_NEAR(dem::solidVolume(p, 0, Vec3::Zero(), 0, 1, -1, 2), sphereVolume(0.25), 1e-15);
}

TEST(PercolationStatsPorosity, simpleCubicLatticeHasSolidFractionPiOverSix)
{
    // Spheres of D on a simple cubic lattice of spacing D fill pi/6 of
    // space. In a column of radius 30 D filled with every lattice sphere
    // that fits, the core (one D off the wall, bottom and top) cuts spheres
    // along a circle; the cut's contribution to the fraction falls as
    // (D/R_core)^(3/2) (the Fourier series of the z-averaged lattice
    // integrated over a disk), about 1e-3 here: the tolerance. The bed top
    // is the top layer's centre plus D/sqrt(6): there the section
    // pi (D^2/4 - u^2) / D^2 of a lattice cell is half of pi/6 (to the
    // error of the D/50 plane spacing and the linear interpolation, 1e-4 D).
    const double D = 0.01;
    const double R = 30 * D;
    const int layers = 8;
    const dem::Particles p = spheres(cubicLatticeInColumn(D, R, layers, Vec3::Zero()), 0.5 * D);
    const dem::BedPorosity b = dem::bedPorosity(p, 0, 0.0, 1.0, R, 30);

    EXPECT_NEAR(b.diameter, D, 1e-12 * D);
    // The core's heights [D, zTop - D] are not whole lattice periods: the
    // lattice's fraction over them is the mean of the section
    // pi (D^2/4 - u^2) / D^2 (u from the nearest layer centre) over z.
    const auto sectionIntegral = [&](double z) // int_0^z of the section fraction
    {
        const double periods = std::floor(z / D);
        const double u = z - periods * D - 0.5 * D;
        const double partial = pi * (0.25 * D * D * (u + 0.5 * D) - (u * u * u + D * D * D / 8) / 3);
        return (periods * pi * D * D * D / 6 + partial) / (D * D);
    };
    const double z1 = D;
    const double z2 = b.zTop - D;
    const double latticeFraction = (sectionIntegral(z2) - sectionIntegral(z1)) / (z2 - z1);
    EXPECT_NEAR(sectionIntegral(4 * D) / (4 * D), pi / 6, 1e-15);
    EXPECT_NEAR(1 - b.porosityBulk, latticeFraction, 1e-3);
    const double zTopExpected = (layers - 0.5) * D + D / std::sqrt(6.0);
    EXPECT_NEAR(b.zTop, zTopExpected, 2e-3 * D);
    EXPECT_NEAR(b.height, b.zTop, 1e-15);

    // Column and bed values by an independent count: every sphere wholly
    // inside r < R, so the bed region [0, zTop] holds the whole spheres of
    // the first 7 layers plus the top layer's part below zTop (a slice).
    const double perLayer = double(p.size()) / layers;
    const double u = zTopExpected - (layers - 0.5) * D; // above the top centres
    const double sliceTop = pi * (0.25 * D * D * u - u * u * u / 3);
    const double topLayer = 0.5 * pi * D * D * D / 6 + sliceTop;
    const double solidBed = perLayer * ((layers - 1) * pi * D * D * D / 6 + topLayer);
    EXPECT_NEAR(1 - b.porosityBed, solidBed / (pi * R * R * zTopExpected), 2e-3);

    // The annuli partition the column over the same heights: their
    // area-weighted porosity is the column porosity.
    double weighted = 0;
    for (std::size_t k = 0; k < b.porosityRadial.size(); ++k)
    {
        weighted += b.porosityRadial[k] * (b.rOuter[k] * b.rOuter[k] - b.rInner[k] * b.rInner[k]);
    }
    EXPECT_NEAR(weighted / (R * R), b.porosityColumn, 1e-12);
    EXPECT_EQ(b.porosityRadial.size(), 30u);
    EXPECT_NEAR(b.rOuter.back(), R, 1e-15);
}

TEST(PercolationStatsPorosity, singleSphereBinOfARadialProfile)
{
    // One sphere of D on the axis of a bin of radius D/2 and height D: it
    // fills (pi D^3 / 6) / (pi D^2 / 4 D) = 2/3 of it. Through bedPorosity:
    // a column of such spheres (a string) of 10 D with radius 1.5 D; the
    // first annulus [0, 0.5 D] over zBottom + D..zTop - D holds 2/3.
    const double D = 0.01;
    std::vector<Vec3> c;
    for (int k = 0; k < 10; ++k)
    {
        c.push_back(Vec3(0, 0, (k + 0.5) * D));
    }
    const dem::BedPorosity b = dem::bedPorosity(spheres(c, 0.5 * D), 0, 0, 1, 1.5 * D, 3);
    // The profile's z range spans zTop - 2 D - zBottom, not whole periods:
    // the fraction in [0, D/2] is that of a string over the range.
    const double z1 = D;
    const double z2 = b.zTop - D;
    double solid = 0;
    for (const Vec3& x : c)
    {
        const double u1 = std::max(z1 - x.z(), -0.5 * D);
        const double u2 = std::min(z2 - x.z(), 0.5 * D);
        if (u2 > u1)
        {
            solid += pi * (0.25 * D * D * (u2 - u1) - (u2 * u2 * u2 - u1 * u1 * u1) / 3);
        }
    }
    EXPECT_NEAR(1 - b.porosityRadial[0], solid / (pi * 0.25 * D * D * (z2 - z1)), 1e-12);
    EXPECT_NEAR(b.porosityRadial[1], 1.0, 1e-15);
    EXPECT_NEAR(b.porosityRadial[2], 1.0, 1e-15);
}

TEST(PercolationStatsPorosity, badBedsNameTheArgument)
{
    const double D = 0.01;
    const dem::Particles p = spheres(cubicLatticeInColumn(D, 5 * D, 6, Vec3::Zero()), 0.5 * D);
    const auto keyword = [&](double zMin, double zMax, double R, int bins, int group)
    {
        try
        {
            dem::bedPorosity(p, group, zMin, zMax, R, bins);
        }
        catch (const dem::ParameterError& e)
        {
            return e.keyword();
        }
        return std::string("no exception");
    };
    EXPECT_EQ(keyword(0, 1, 5 * D, 0, 0), "bedPorosity.radialBins");
    EXPECT_EQ(keyword(0, 1, 5 * D, 10, 7), "bedPorosity.group");
    EXPECT_EQ(keyword(0, 2.5 * D, 5 * D, 10, 0), "bedPorosity.zMax"); // lower than 3 D
    EXPECT_EQ(keyword(0, 1, 0.9 * D, 10, 0), "bedPorosity.radius");
    EXPECT_EQ(keyword(0, 1, 5 * D, 10, 0), "no exception");
}

TEST(PercolationStatsPorosity, benyahiaONeillCorrelationForSpheres)
{
    // eps = 0.390 + 1.740 / (Dc/D + 1.140)^2 (Benyahia & O'Neill 2005); the
    // published example Dc/D = 50 gives 0.3906653157443224 (python-fluids,
    // voidage_Benyahia_Oneil_spherical(Dp=0.001, Dt=0.05)).
    EXPECT_NEAR(dem::benyahiaONeillPorosity(50), 0.3906653157443224, 1e-15);
    EXPECT_NEAR(dem::benyahiaONeillPorosity(15), 0.390 + 1.740 / (16.14 * 16.14), 1e-15);
    EXPECT_THROW(dem::benyahiaONeillPorosity(1.0), dem::ParameterError);
    EXPECT_THROW(dem::benyahiaONeillPorosity(60), dem::ParameterError);
}
