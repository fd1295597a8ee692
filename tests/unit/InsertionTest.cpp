// Random insertion: deterministic for a seed, no overlap (among the new
// particles and with those already there), every sphere entirely inside its
// region, diameters from the group's distribution (its bounds, and the
// uniform distribution by a Kolmogorov-Smirnov test), and clear of spheres
// outside the region that reach into it.
#include "TestSupport.hpp"

#include "demLib/Error.hpp"
#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace
{

using demTest::Vec3;

std::unique_ptr<dem::System> emptySystem()
{
    dem::GroupParams fines = demTest::group("fines", "glass", 0);
    fines.diameterMin = 0.001;
    fines.diameterMax = 0.003;
    return std::make_unique<dem::System>(demTest::simulation(Vec3(0, 0, -9.81), 1e-5),
        std::vector<dem::MaterialParams>{demTest::material("glass", 1e8, 0.3, 2500, 0.3)},
        std::vector<dem::GroupParams>{demTest::group("packing", "glass", 0.01), fines}, std::vector<dem::WallParams>{});
}

dem::InsertionParams cylinderInsertion(std::uint64_t seed)
{
    dem::InsertionParams ins;
    ins.group = "fines";
    ins.count = 400;
    ins.seed = seed;
    ins.velocity = Vec3(0, 0, -0.1);
    ins.region.shape = dem::InsertionRegion::Shape::cylinder;
    ins.region.centre = Vec3(0.01, -0.02, 0.05);
    ins.region.radius = 0.02;
    ins.region.height = 0.03;
    return ins;
}

/// Smallest gap |xi - xj| - ri - rj over all pairs (brute force).
double smallestGap(const dem::Particles& p)
{
    double gap = 1e9;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        for (std::size_t j = i + 1; j < p.size(); ++j)
        {
            gap = std::min(gap, (p.x[j] - p.x[i]).norm() - p.radius[i] - p.radius[j]);
        }
    }
    return gap;
}

} // namespace

TEST(RandomInsertion, DeterministicForASeed)
{
    auto a = emptySystem();
    auto b = emptySystem();
    auto c = emptySystem();
    ASSERT_EQ(a->insertRandom(cylinderInsertion(42)), 400);
    ASSERT_EQ(b->insertRandom(cylinderInsertion(42)), 400);
    ASSERT_EQ(c->insertRandom(cylinderInsertion(43)), 400);
    const auto& pa = a->particles();
    const auto& pb = b->particles();
    const auto& pc = c->particles();
    std::size_t differentFromOtherSeed = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        EXPECT_EQ(pa.x[i], pb.x[i]) << i;
        EXPECT_EQ(pa.radius[i], pb.radius[i]) << i;
        differentFromOtherSeed += (pa.x[i] != pc.x[i]) ? 1 : 0;
    }
    EXPECT_EQ(differentFromOtherSeed, pa.size()) << "another seed gives another placement";
}

TEST(RandomInsertion, CylinderNoOverlapAllInsideRegion)
{
    auto s = emptySystem();
    const auto ins = cylinderInsertion(7);
    ASSERT_EQ(s->insertRandom(ins), ins.count);
    const auto& p = s->particles();
    ASSERT_EQ(p.size(), std::size_t(ins.count));
    EXPECT_GE(smallestGap(p), 0.0);
    const auto& reg = ins.region;
    const double tol = 1e-12;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Vec3 d = p.x[i] - reg.centre;
        const double r = p.radius[i];
        EXPECT_LE(std::hypot(d.x(), d.y()) + r, reg.radius + tol) << i;
        EXPECT_GE(d.z() - r, -tol) << i;
        EXPECT_LE(d.z() + r, reg.height + tol) << i;
        EXPECT_GE(2 * r, 0.001 - tol);
        EXPECT_LE(2 * r, 0.003 + tol);
        EXPECT_EQ(p.v[i], ins.velocity);
        EXPECT_EQ(p.group[i], 1);
    }
}

TEST(RandomInsertion, DiametersFollowTheUniformDistributionOfTheGroup)
{
    // diameterMin = 1 mm, diameterMax = 3 mm: uniform, F(d) = (d - 1 mm) / 2 mm.
    // Kolmogorov-Smirnov distance of the 400 inserted diameters from F below
    // 1.63 / sqrt(400) = 0.082 (the 1 % critical value; deterministic for the
    // seed); mean 2 mm and variance (2 mm)^2 / 12 within four standard errors.
    // Measured: distance 0.045, mean 1.981 mm (0.65 standard errors), variance
    // 1.012 times (2 mm)^2 / 12 (0.27 standard errors).
    auto s = emptySystem();
    const auto ins = cylinderInsertion(7);
    ASSERT_EQ(s->insertRandom(ins), ins.count);
    std::vector<double> d;
    for (double r : s->particles().radius)
    {
        d.push_back(2 * r);
    }
    std::sort(d.begin(), d.end());
    const double n = double(d.size());
    double ks = 0, mean = 0;
    for (std::size_t k = 0; k < d.size(); ++k)
    {
        const double f = (d[k] - 0.001) / 0.002;
        ks = std::max({ks, std::abs(f - double(k) / n), std::abs(f - double(k + 1) / n)});
        mean += d[k] / n;
    }
    double var = 0;
    for (double x : d)
    {
        var += (x - mean) * (x - mean) / (n - 1);
    }
    EXPECT_LT(ks, 1.63 / std::sqrt(n));
    const double sigma2 = 0.002 * 0.002 / 12;
    EXPECT_NEAR(mean, 0.002, 4 * std::sqrt(sigma2 / n));
    // variance of the sample variance: (mu4 - sigma^4) / n = 0.8 sigma^4 / n for a uniform distribution
    EXPECT_NEAR(var / sigma2, 1.0, 4 * std::sqrt(0.8 / n));
}

TEST(RandomInsertion, BoxAroundExistingParticlesNoOverlap)
{
    // Large spheres first, then fines in the same box: no fine overlaps a
    // large sphere, all inside the box.
    auto s = emptySystem();
    dem::InsertionParams big;
    big.group = "packing";
    big.count = 20;
    big.seed = 1;
    big.region.shape = dem::InsertionRegion::Shape::box;
    big.region.boxMin = Vec3(0, 0, 0);
    big.region.boxMax = Vec3(0.05, 0.05, 0.05);
    ASSERT_EQ(s->insertRandom(big), 20);
    dem::InsertionParams fine = big;
    fine.group = "fines";
    fine.count = 500;
    fine.seed = 2;
    ASSERT_EQ(s->insertRandom(fine), 500);
    const auto& p = s->particles();
    ASSERT_EQ(p.size(), 520u);
    EXPECT_GE(smallestGap(p), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        for (int c = 0; c < 3; ++c)
        {
            EXPECT_GE(p.x[i][c] - p.radius[i], -1e-12);
            EXPECT_LE(p.x[i][c] + p.radius[i], 0.05 + 1e-12);
        }
    }
}

TEST(RandomInsertion, OverfullRegionIsReported)
{
    // 100 spheres of 10 mm cannot fit in a 20 mm cube.
    auto s = emptySystem();
    dem::InsertionParams ins;
    ins.group = "packing";
    ins.count = 100;
    ins.maxAttemptsPerParticle = 200;
    ins.region.shape = dem::InsertionRegion::Shape::box;
    ins.region.boxMin = Vec3(0, 0, 0);
    ins.region.boxMax = Vec3(0.02, 0.02, 0.02);
    EXPECT_THROW(s->insertRandom(ins), dem::SimulationError);
}

TEST(RandomInsertion, SpheresOutsideTheRegionThatReachIntoItAreAvoided)
{
    // A wall of 10 mm spheres whose centres lie outside the box region, each
    // reaching 4 mm into it across a face, an edge or a corner: the fines
    // inserted in the box (up to 3 mm) keep clear of them (one more, farther
    // out, reaches no place in the box).
    auto s = emptySystem();
    const double r = 0.005;
    const Vec3 lo(0, 0, 0), hi(0.03, 0.03, 0.03);
    std::vector<Vec3> centres;
    for (double u : {0.005, 0.015, 0.025})
    {
        for (double v : {0.005, 0.015, 0.025})
        {
            centres.emplace_back(u, v, -0.001);       // below the bottom face
            centres.emplace_back(u, 0.031, v);        // beyond the face y = hi
        }
    }
    centres.emplace_back(0.031, 0.031, 0.031);        // beyond the corner
    centres.emplace_back(-0.0009, 0.015, 0.015);      // 0.9 mm outside x = lo
    centres.emplace_back(0.0357, 0.015, 0.015);       // 5.7 mm out: clear of the box
    for (const Vec3& c : centres)
    {
        s->addParticle(0, 2 * r, c, Vec3::Zero());
    }
    dem::InsertionParams fine;
    fine.group = "fines";
    fine.count = 700;
    fine.seed = 5;
    fine.region.shape = dem::InsertionRegion::Shape::box;
    fine.region.boxMin = lo;
    fine.region.boxMax = hi;
    ASSERT_EQ(s->insertRandom(fine), 700);
    // the fines' gaps, to one another and to the wall (whose spheres touch)
    const dem::Particles& p = s->particles();
    double gap = 1e9;
    for (std::size_t i = centres.size(); i < p.size(); ++i)
    {
        for (std::size_t j = 0; j < i; ++j)
        {
            gap = std::min(gap, (p.x[j] - p.x[i]).norm() - p.radius[i] - p.radius[j]);
        }
    }
    EXPECT_GE(gap, 0.0);
    EXPECT_LT(gap, 1e-3) << "the fines fill the box up to the wall";
}
