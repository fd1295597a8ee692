// Divided void fraction (satellite points) and Ergun's law, against results
// derived by hand: the moments of a uniform solid sphere, the partition of a
// sphere cut by a plane through its centre, the volume of a unit sphere
// beyond a plane (spherical cap) and inside a quarter-space (a box edge,
// by quadrature of the circular segment), Ergun's two regimes.
//
// Tolerances of the partition tests. The points are the centres of an n^3
// lattice inside the sphere; a plane moving through the sphere changes the
// count in steps, one lattice plane at a time, so the error depends on where
// the plane lies: within a lattice plane it is of the order of one plane's
// weight (0.13 at n = 5). The planes are put half-way between two lattice
// planes (each lattice plane then stands for the slab around it, a midpoint
// rule); what is left is the error of counting lattice points in the
// sphere's circular sections. Measured (worst over the mid-planes):
//   n = 5 (the solver's default): cap 1.01e-2, quarter-space 8.7e-3
//   n = 10:                       cap 3.0e-3,  quarter-space 2.1e-3
// i.e. about h^1.75 (h = 2/n). The tolerances are 25 % above the measured
// worst: 1.25e-2 and 1.1e-2 at n = 5, 3.75e-3 and 2.6e-3 at n = 10. Points
// that fill the cube [-1, 1]^3 instead of the sphere (rescaled to the same
// <r^2>) err by 3.1e-2 / 2.0e-2 at n = 5 and 3.4e-2 / 2.1e-2 at n = 10.

#include "demLib/Error.hpp"
#include "demLib/VoidFraction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace dem;

TEST(VoidFraction, DividedPointsHaveTheCentroidAndSecondMomentOfASolidSphere)
{
    for (int n : {3, 4, 5, 7})
    {
        const std::vector<Vec3> pts = dividedPoints(n);
        ASSERT_GT(pts.size(), 0u);
        Vec3 mean = Vec3::Zero();
        double r2 = 0;
        for (const Vec3& p : pts)
        {
            mean += p;
            r2 += p.squaredNorm();
        }
        mean /= double(pts.size());
        r2 /= double(pts.size());
        EXPECT_LT(mean.norm(), 1e-12) << "n = " << n;
        // uniform solid sphere of radius 1: <r^2> = 3/5 (dividedPoints
        // rescales the lattice to it: this checks the rescaling; that the
        // points fill the sphere, not another body, the partition tests below)
        EXPECT_NEAR(r2, 0.6, 1e-12) << "n = " << n;
    }
}

TEST(VoidFraction, DividedPointsSplitASphereCutThroughItsCentreInHalves)
{
    // Even n: no point on the plane x = 0; the lattice is symmetric
    const std::vector<Vec3> pts = dividedPoints(6);
    long left = 0;
    for (const Vec3& p : pts)
    {
        left += p.x() < 0;
    }
    EXPECT_EQ(2 * left, long(pts.size()));
}

namespace
{

/// The distinct x of the points (the lattice planes), ascending.
std::vector<double> latticePlanes(const std::vector<Vec3>& pts)
{
    std::vector<double> xs;
    for (const Vec3& p : pts)
    {
        xs.push_back(p.x());
    }
    std::sort(xs.begin(), xs.end());
    std::vector<double> planes;
    for (double x : xs)
    {
        if (planes.empty() || x - planes.back() > 1e-9)
        {
            planes.push_back(x);
        }
    }
    return planes;
}

/// The planes x = a half-way between two lattice planes at a >= 0, and
/// half a spacing beyond the outermost one, inside the unit sphere.
std::vector<double> midPlanes(const std::vector<Vec3>& pts)
{
    const std::vector<double> planes = latticePlanes(pts);
    std::vector<double> mids;
    for (std::size_t k = 0; k + 1 < planes.size(); ++k)
    {
        const double a = 0.5 * (planes[k] + planes[k + 1]);
        if (a >= 0)
        {
            mids.push_back(a);
        }
    }
    if (planes.size() >= 2)
    {
        const double beyond = planes.back() + 0.5 * (planes.back() - planes[planes.size() - 2]);
        if (beyond < 1)
        {
            mids.push_back(beyond);
        }
    }
    return mids;
}

/// Volume fraction of the unit sphere beyond the plane x = a (spherical cap).
double capFraction(double a)
{
    return a >= 1 ? 0.0 : (1 - a) * (1 - a) * (2 + a) / 4.0;
}

/// Area of the part y > b of a disc of radius rho (circular segment).
double segmentArea(double rho, double b)
{
    if (b >= rho)
    {
        return 0;
    }
    if (b <= -rho)
    {
        return M_PI * rho * rho;
    }
    return rho * rho * std::acos(b / rho) - b * std::sqrt(rho * rho - b * b);
}

/// Volume fraction of the unit sphere in x > a, y > b (a, b >= 0): the
/// segments of its sections x = const, by Simpson's rule (2000 intervals;
/// the integrand is smooth but for a square root at the far end: error
/// below 1e-6).
double quarterSpaceFraction(double a, double b)
{
    if (a >= 1)
    {
        return 0;
    }
    const int m = 2000;
    const double h = (1 - a) / m;
    double sum = 0;
    for (int i = 0; i <= m; ++i)
    {
        const double x = a + i * h;
        const double w = (i == 0 || i == m) ? 1 : (i % 2 ? 4 : 2);
        sum += w * segmentArea(std::sqrt(std::max(0.0, 1 - x * x)), b);
    }
    return sum * h / 3 / (4 * M_PI / 3);
}

} // namespace

TEST(VoidFraction, QuarterSpaceQuadratureIsTheCapWhenOneCutMissesTheSphere)
{
    // the quadrature of the test against the closed form it reduces to
    for (double a : {0.0, 0.3, 0.7})
    {
        EXPECT_NEAR(quarterSpaceFraction(a, -2), capFraction(a), 1e-7) << "a = " << a;
    }
    EXPECT_NEAR(quarterSpaceFraction(0, 0), 0.25, 1e-7);
}

TEST(VoidFraction, DividedPointsLieInsideTheSphere)
{
    for (int n : {2, 3, 4, 5, 7, 10})
    {
        for (const Vec3& p : dividedPoints(n))
        {
            EXPECT_LT(p.norm(), 1.0) << "n = " << n;
        }
    }
}

TEST(VoidFraction, DividedPointsBeyondAPlaneHaveTheVolumeOfTheSphericalCap)
{
    // n = 5 (the solver's default) and 10; tolerances: file header
    for (const auto& [n, tolerance] : {std::pair{5, 1.25e-2}, std::pair{10, 3.75e-3}})
    {
        const std::vector<Vec3> pts = dividedPoints(n);
        const std::vector<double> mids = midPlanes(pts);
        ASSERT_GE(mids.size(), std::size_t(n / 2)) << "n = " << n;
        for (double a : mids)
        {
            long in = 0;
            for (const Vec3& p : pts)
            {
                in += p.x() > a;
            }
            EXPECT_NEAR(double(in) / double(pts.size()), capFraction(a), tolerance) << "n = " << n << ", a = " << a;
        }
    }
}

TEST(VoidFraction, DividedPointsInAQuarterSpaceHaveTheSpheresVolumeThere)
{
    // the sphere at a box edge: x > a, y > b; tolerances: file header
    for (const auto& [n, tolerance] : {std::pair{5, 1.1e-2}, std::pair{10, 2.6e-3}})
    {
        const std::vector<Vec3> pts = dividedPoints(n);
        const std::vector<double> mids = midPlanes(pts);
        for (double a : mids)
        {
            for (double b : mids)
            {
                long in = 0;
                for (const Vec3& p : pts)
                {
                    in += (p.x() > a) & (p.y() > b);
                }
                EXPECT_NEAR(double(in) / double(pts.size()), quarterSpaceFraction(a, b), tolerance)
                    << "n = " << n << ", a = " << a << ", b = " << b;
            }
        }
    }
}

TEST(VoidFraction, OneDivisionIsTheCentreAndFewerIsRejected)
{
    const std::vector<Vec3> pts = dividedPoints(1);
    ASSERT_EQ(pts.size(), 1u);
    EXPECT_EQ(pts[0].norm(), 0.0);
    EXPECT_THROW(dividedPoints(0), ParameterError);
}

TEST(VoidFraction, BoundedToEpsMinAndOne)
{
    bool bounded = false;
    EXPECT_DOUBLE_EQ(boundedVoidFraction(0.25, 1.0, 0.1, bounded), 0.75);
    EXPECT_FALSE(bounded);
    EXPECT_DOUBLE_EQ(boundedVoidFraction(0.95, 1.0, 0.1, bounded), 0.1);
    EXPECT_TRUE(bounded);
    EXPECT_DOUBLE_EQ(boundedVoidFraction(0.0, 1.0, 0.1, bounded), 1.0);
    EXPECT_FALSE(bounded);
}

TEST(VoidFraction, ErgunHasItsViscousAndInertialLimits)
{
    const double d = 0.01, rho = 1.2, mu = 1.8e-5, eps = 0.4;
    // Blake-Kozeny (viscous): 150 mu (1-eps)^2 u / (eps^3 d^2)
    const double u = 1e-6;
    EXPECT_NEAR(ergunPressureGradient(u, eps, d, rho, mu) / (150 * mu * 0.36 * u / (0.064 * d * d)), 1.0, 1e-4);
    // Burke-Plummer (inertial): 1.75 rho (1-eps) u^2 / (eps^3 d)
    const double U = 1e3;
    EXPECT_NEAR(ergunPressureGradient(U, eps, d, rho, mu) / (1.75 * rho * 0.6 * U * U / (0.064 * d)), 1.0, 1e-3);
}
