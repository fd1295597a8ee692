// Energy conservation without dissipation: cn = ct = 0, mu_s = 0, mu_r = 0.
// 150 polydisperse spheres (8-12 mm) bouncing under gravity in a closed box
// of six plane walls. The total energy, kinetic + potential + Hertz elastic
// energy 2/5 k delta^(5/2) of every particle and wall contact (computed here
// from the positions, not by the code under test), must stay constant.
//
// Bound: velocity Verlet conserves a shadow energy; the error in the true
// energy is bounded, of order (dt/t_c)^2 of the energy in contact, and does not
// drift. With dt = t_c/50 (t_c of the fastest pair impact, 4 m/s) that bound
// is (dt/t_c)^2 = 4e-4 of the total energy (relative to the floor) if all of
// it were in contact at once. Measured: largest deviation 9.3e-6 (2.3 % of
// that bound: little of the energy is in contact at any time), drift
// (difference of the means of the first and last tenth of the run) 1.9e-6,
// over about 7300 collisions in 0.5 s. Tolerances five times the measured
// values, 5e-5 and 1e-5: another build (vector kernel clone, compiler) takes
// another trajectory of this chaotic gas, with errors of the same size.
#include "TestSupport.hpp"

#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <random>

namespace
{

using demTest::Vec3;

constexpr double youngModulus = 5e7;
constexpr double poisson = 0.3;
constexpr double density = 2500;
constexpr double boxSize = 0.1;
constexpr double boxHeight = 0.2;
const Vec3 gravity(0, 0, -9.81);

std::vector<dem::WallParams> box()
{
    return {demTest::plane("floor", "elastic", Vec3(0, 0, 0), Vec3(0, 0, 1)),
        demTest::plane("top", "elastic", Vec3(0, 0, boxHeight), Vec3(0, 0, -1)),
        demTest::plane("left", "elastic", Vec3(0, 0, 0), Vec3(1, 0, 0)),
        demTest::plane("right", "elastic", Vec3(boxSize, 0, 0), Vec3(-1, 0, 0)),
        demTest::plane("front", "elastic", Vec3(0, 0, 0), Vec3(0, 1, 0)),
        demTest::plane("back", "elastic", Vec3(0, boxSize, 0), Vec3(0, -1, 0))};
}

/// Kinetic + potential (zero at z = 0) + Hertz elastic energy, brute force.
double totalEnergy(const dem::System& s)
{
    const auto& p = s.particles();
    const double eStar = demTest::effectiveModulus(youngModulus, poisson, youngModulus, poisson);
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double m = p.mass[i];
        const double r = p.radius[i];
        e += 0.5 * m * p.v[i].squaredNorm() + 0.5 * 0.4 * m * r * r * p.omega[i].squaredNorm();
        e -= m * gravity.dot(p.x[i]);
        for (std::size_t j = i + 1; j < p.size(); ++j)
        {
            const double d = p.radius[i] + p.radius[j] - (p.x[j] - p.x[i]).norm();
            e += demTest::hertzEnergy(eStar, r * p.radius[j] / (r + p.radius[j]), d);
        }
        for (const auto& w : box())
        {
            const double d = r - (p.x[i] - w.point).dot(w.normal);
            e += demTest::hertzEnergy(eStar, r, d);
        }
    }
    return e;
}

} // namespace

TEST(EnergyConservation, ElasticFrictionlessGasInBoxConservesTotalEnergy)
{
    auto mat = demTest::material("elastic", youngModulus, poisson, density, 0.0, 0.0, 0.0);
    dem::GroupParams grains = demTest::group("grains", "elastic", 0);
    grains.diameterMin = 0.008;
    grains.diameterMax = 0.012;
    // t_c of the fastest impact: two 8 mm spheres closing at 4 m/s
    const double m8 = demTest::sphereMass(0.008, density);
    const double tc = demTest::hertzContactTime(0.5 * m8, 0.002, youngModulus / (2 * (1 - poisson * poisson)), 4.0);
    auto sim = demTest::simulation(gravity, tc / 50);
    dem::System s(sim, {mat}, {grains}, box());

    dem::InsertionParams ins;
    ins.group = "grains";
    ins.count = 150;
    ins.region.shape = dem::InsertionRegion::Shape::box;
    ins.region.boxMin = Vec3(0, 0, 0);
    ins.region.boxMax = Vec3(boxSize, boxSize, boxHeight);
    ins.seed = 3;
    ASSERT_EQ(s.insertRandom(ins), 150);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> gauss(0.0, 0.3);
    for (auto& v : s.particles().v)
    {
        v = Vec3(gauss(rng), gauss(rng), gauss(rng));
    }

    const double e0 = totalEnergy(s);
    const long steps = long(0.5 / s.timeStep());
    const int samples = 200;
    std::vector<double> e;
    double worst = 0;
    double contactSteps = 0;
    for (int k = 0; k < samples; ++k)
    {
        for (long n = 0; n < steps / samples; ++n)
        {
            s.step();
            contactSteps += double(s.stats().activeContacts + s.stats().wallContacts);
        }
        e.push_back(totalEnergy(s));
        worst = std::max(worst, std::abs(e.back() - e0) / e0);
    }
    double first = 0, last = 0;
    for (int k = 0; k < samples / 10; ++k)
    {
        first += e[std::size_t(k)] / (samples / 10);
        last += e[std::size_t(samples - 1 - k)] / (samples / 10);
    }
    EXPECT_LT(worst, 5e-5) << "largest deviation of the total energy";
    EXPECT_LT(std::abs(last - first) / e0, 1e-5) << "drift";
    // the run is a real test: many collisions (a collision lasts about 50 steps)
    const double collisions = contactSteps / 50;
    EXPECT_GT(collisions, 1000) << "collisions";
}
