// The constant forces on a group and the settle criterion, on particles in
// free flight (no contact), against closed forms derived here:
// - a particle of a group with weightFraction k and bodyForce F under
//   gravity g moves with the constant acceleration a = (1 - k) g + F / m
//   (GroupParams: the paper's upward force f_e = -k m g): velocity Verlet
//   is exact for a constant force, so x(t) = x0 + v0 t + a t^2 / 2 and
//   v(t) = v0 + a t to round-off (1000 steps of relative round-off 1e-16
//   on positions below 1 m: < 1e-13 m; tolerances 1e-12 m and 1e-12 m/s);
// - settle(threshold) stops at the first check (every checkInterval steps)
//   at which the kinetic energy per mobile particle is below threshold:
//   particles thrown upward at v0 have m (v0 - g t)^2 / 2 each, below
//   threshold = m w^2 / 2 from t* = (v0 - w) / g on; the check that stops
//   is within checkInterval steps after t*.
#include "TestSupport.hpp"

#include "demLib/Preparation.hpp"
#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace
{

using demTest::Vec3;

constexpr double diameter = 0.002;
constexpr double density = 2500;
const Vec3 gravity(0, 0, -9.81);

std::unique_ptr<dem::System> freeFlight(const std::vector<dem::GroupParams>& groups, double dt)
{
    auto sim = demTest::simulation(gravity, dt);
    sim.domainMin = Vec3::Constant(-10);
    sim.domainMax = Vec3::Constant(10);
    return std::make_unique<dem::System>(sim,
        std::vector<dem::MaterialParams>{demTest::material("glass", 1e8, 0.3, density, 0.3, 0, 0.3)}, groups,
        std::vector<dem::WallParams>{});
}

} // namespace

TEST(GroupForces, WeightFractionAndBodyForceGiveTheConstantAccelerationOfTheirSum)
{
    const double m = demTest::sphereMass(diameter, density);
    dem::GroupParams plain = demTest::group("plain", "glass", diameter);
    dem::GroupParams lifted = demTest::group("lifted", "glass", diameter);
    lifted.weightFraction = 0.3;
    lifted.bodyForce = Vec3(2e-5, -1e-5, 4e-5); // N, of the order of the weight (1.03e-4 N)
    const double dt = 1e-4;
    const long steps = 1000;
    auto s = freeFlight({plain, lifted}, dt);
    const Vec3 x0(0, 0, 0), x1(0.5, 0, 0); // far apart: no contact
    const Vec3 v0(0.1, 0.2, 0.5);
    s->addParticle(0, diameter, x0, v0);
    s->addParticle(1, diameter, x1, v0);
    s->step(steps);
    const double t = steps * dt;
    ASSERT_NEAR(s->time(), t, 1e-12);
    const Vec3 a[2] = {gravity, (1 - 0.3) * gravity + lifted.bodyForce / m};
    const Vec3 start[2] = {x0, x1};
    const auto& p = s->particles();
    for (std::size_t i = 0; i < 2; ++i)
    {
        const Vec3 x = start[i] + v0 * t + 0.5 * a[i] * t * t;
        const Vec3 v = v0 + a[i] * t;
        EXPECT_LE((p.x[i] - x).norm(), 1e-12)
            << "particle " << i << " at " << p.x[i].transpose() << ", expected " << x.transpose();
        EXPECT_LE((p.v[i] - v).norm(), 1e-12)
            << "particle " << i << ": v " << p.v[i].transpose() << ", expected " << v.transpose();
        EXPECT_EQ(p.omega[i].norm(), 0.0);
    }
}

TEST(GroupForces, SettleStopsAtTheFirstCheckWithTheKineticEnergyPerParticleBelowTheThreshold)
{
    // four particles thrown upward at v0 = 1 m/s, threshold at w = 0.2 m/s:
    // t* = 0.8 / 9.81 = 0.0815 s (a criterion on the total energy of the four
    // would stop at |v| < 0.1 m/s, t = 0.0917 s)
    const double dt = 1e-4;
    const long interval = 10;
    const double v0 = 1.0, w = 0.2;
    const double m = demTest::sphereMass(diameter, density);
    const double threshold = 0.5 * m * w * w;
    const double tStar = (v0 - w) / 9.81;
    auto thrown = [&]()
    {
        auto s = freeFlight({demTest::group("fines", "glass", diameter)}, dt);
        for (int k = 0; k < 4; ++k)
        {
            s->addParticle(0, diameter, Vec3(0.1 * k, 0, 0), Vec3(0, 0, v0));
        }
        return s;
    };
    auto s = thrown();
    EXPECT_TRUE(s->settle(threshold, 1.0, interval));
    EXPECT_GE(s->time(), tStar);
    EXPECT_LT(s->time(), tStar + (interval + 1) * dt);
    EXPECT_LT(s->kineticEnergy() / 4, threshold);
    // not settled within a shorter time: false, after at least that time
    auto early = thrown();
    EXPECT_FALSE(early->settle(threshold, 0.05, interval));
    EXPECT_GE(early->time(), 0.05 - 1e-12);
    EXPECT_LT(early->time(), 0.05 + (interval + 1) * dt);
}

// The progress of a settling (the solver's log line for a packing that
// settles for minutes): after every check that does not end it, at most
// once per progressSeconds (0: every check), the time settled, the steps and
// the kinetic energy per particle of free flight, v(t) = v0 - g t.
TEST(GroupForces, SettleProgressReportsEachCheckWithTheFreeFlightEnergy)
{
    const double dt = 1e-4;
    const long interval = 10;
    const double v0 = 1.0;
    const double m = demTest::sphereMass(diameter, density);
    auto s = freeFlight({demTest::group("fines", "glass", diameter)}, dt);
    for (int k = 0; k < 4; ++k)
    {
        s->addParticle(0, diameter, Vec3(0.1 * k, 0, 0), Vec3(0, 0, v0));
    }
    dem::PreparationStage stage;
    stage.insertion.group = "fines";
    stage.settle.enabled = true;
    stage.settle.threshold = 0.5 * m * 0.2 * 0.2; // |v| = 0.2 m/s at t = 0.0815 s
    stage.settle.maxTime = 1.0;
    stage.settle.checkInterval = interval;
    std::vector<dem::SettleProgress> seen;
    const auto report = dem::settleStage(*s, stage, dt, dt,
        [&](const dem::SettleProgress& p) { seen.push_back(p); }, 0.0);
    ASSERT_TRUE(report.settled);
    // the checks at 10, 20, ... steps until the one that ends it
    ASSERT_EQ(long(seen.size()), report.steps / interval - 1);
    for (std::size_t k = 0; k < seen.size(); ++k)
    {
        const long steps = long(k + 1) * interval;
        EXPECT_EQ(seen[k].steps, steps);
        EXPECT_NEAR(seen[k].time, double(steps) * dt, 1e-12);
        const double v = v0 - 9.81 * double(steps) * dt;
        EXPECT_NEAR(seen[k].kineticEnergy, 0.5 * m * v * v, 1e-9 * 0.5 * m * v0 * v0) << "check " << k;
        EXPECT_GE(seen[k].wallSeconds, k == 0 ? 0.0 : seen[k - 1].wallSeconds);
    }
    // at most one line per progressSeconds: none in a settling this short
    auto quiet = freeFlight({demTest::group("fines", "glass", diameter)}, dt);
    quiet->addParticle(0, diameter, Vec3::Zero(), Vec3(0, 0, v0));
    long calls = 0;
    dem::settleStage(*quiet, stage, dt, dt, [&](const dem::SettleProgress&) { ++calls; }, 3600.0);
    EXPECT_EQ(calls, 0);
}
