// Walls that switch off and walls that move, against closed forms derived
// here (a sphere of radius r, mass m on a horizontal floor, gravity g):
// - a floor active until t_off under a sphere resting on it: after t_off
//   the sphere falls freely from rest, z(t) = z0 - g (t - t_off)^2 / 2 (the
//   switch-off lies within a step: error of order g dt (t - t_off));
// - a floor rising at V carries the resting sphere: z(t) - z0 = V t once the
//   start's oscillation of the contact has died (the preload keeps it closed);
// - a floor sliding at U (a belt) under a resting sphere with Coulomb
//   friction: friction accelerates and spins it until its contact point
//   moves with the belt; the angular momentum about the contact point is
//   conserved in the belt's frame, m (v - U) r + (2/5) m r^2 omega_y = const,
//   so it rolls at v = (2/7) U with omega_y = -(5/7) U / r (slipping for
//   t_s = 2 U / (7 mu g) = 5.8 ms). The Mindlin spring leaves a damped
//   oscillation about that state.
// The oscillations of the contact (periods of a few ms, damping ratios of
// order 0.1) have decayed to round-off after the 0.1-0.2 s of the runs:
// measured 2e-18 m and 1e-15 U; tolerances 1e-12 m and 1e-9 U (round-off
// of other builds), orders of magnitude below any error of the model.
#include "TestSupport.hpp"

#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace
{

using demTest::Vec3;

constexpr double youngModulus = 1e8;
constexpr double poisson = 0.3;
constexpr double density = 2500;
constexpr double diameter = 0.01;
constexpr double radius = 0.005;
constexpr double g = 9.81;

/// The static overlap of the sphere's weight on the floor: m g = 4/3 E* sqrt(r) delta^(3/2).
double staticOverlap()
{
    const double eStar = demTest::effectiveModulus(youngModulus, poisson, youngModulus, poisson);
    const double m = demTest::sphereMass(diameter, density);
    return std::pow(m * g / demTest::hertzStiffness(eStar, radius), 2.0 / 3.0);
}

std::unique_ptr<dem::System> onFloor(const dem::WallParams& floor)
{
    auto sim = demTest::simulation(Vec3(0, 0, -g), 0, dem::RollingModel::none);
    auto s = std::make_unique<dem::System>(sim,
        std::vector<dem::MaterialParams>{demTest::material("glass", youngModulus, poisson, density, 0.5, 0, 0.3)},
        std::vector<dem::GroupParams>{demTest::group("balls", "glass", diameter)}, std::vector<dem::WallParams>{floor});
    s->addParticle(0, diameter, Vec3(0, 0, radius - staticOverlap()));
    return s;
}

long stepsFor(const dem::System& s, double t)
{
    return long(std::lround(t / s.timeStep()));
}

} // namespace

TEST(WallSchedule, ASphereRestingOnAFloorThatSwitchesOffFallsFreely)
{
    const double tOff = 0.05;
    auto floor = demTest::plane("floor", "glass", Vec3::Zero(), Vec3(0, 0, 1));
    floor.activeUntil = tOff;
    auto ps = onFloor(floor);
    dem::System& s = *ps;
    const double z0 = s.particles().x[0].z();
    s.step(stepsFor(s, 0.04));
    // resting: the overlap of its weight
    EXPECT_NEAR(s.particles().x[0].z(), z0, 1e-3 * staticOverlap());
    s.step(stepsFor(s, 0.11));
    const double fall = 0.5 * g * std::pow(s.time() - tOff, 2);
    // error of the switch-off time (one step): g dt (t - t_off) = 2.7e-5 m
    // (measured 1.2e-5 m)
    EXPECT_NEAR(s.particles().x[0].z(), z0 - fall, 3 * g * s.timeStep() * (s.time() - tOff))
        << "fell " << z0 - s.particles().x[0].z() << " m, free fall " << fall << " m";
    EXPECT_EQ(s.stats().wallContacts, 0u);
}

TEST(MovingWall, AFloorRisingAtConstantSpeedCarriesTheSphereRestingOnIt)
{
    const double V = 0.02;
    auto floor = demTest::plane("floor", "glass", Vec3::Zero(), Vec3(0, 0, 1));
    floor.velocity = Vec3(0, 0, V);
    auto ps = onFloor(floor);
    dem::System& s = *ps;
    const double z0 = s.particles().x[0].z();
    s.step(stepsFor(s, 0.2));
    const double t = s.time();
    // riding on the floor, V t = 4 mm up (header: tolerance)
    EXPECT_NEAR(s.particles().x[0].z() - z0, V * t, 1e-12);
    EXPECT_NEAR(s.wallPoint(0).z(), V * t, 1e-12);
}

TEST(MovingWall, ASphereOnABeltRollsAtTwoSeventhsOfItsSpeed)
{
    const double U = 0.1;
    auto belt = demTest::plane("belt", "glass", Vec3::Zero(), Vec3(0, 0, 1));
    belt.velocity = Vec3(U, 0, 0);
    auto ps = onFloor(belt);
    dem::System& s = *ps;
    s.step(stepsFor(s, 0.1)); // 17 slipping times
    const auto& p = s.particles();
    // header: tolerance
    EXPECT_NEAR(p.v[0].x(), 2.0 / 7.0 * U, 1e-9 * U) << "v " << p.v[0].transpose();
    EXPECT_NEAR(p.omega[0].y(), -5.0 / 7.0 * U / radius, 1e-9 * U / radius) << "omega " << p.omega[0].transpose();
    EXPECT_NEAR(p.v[0].y(), 0.0, 1e-9);
}
