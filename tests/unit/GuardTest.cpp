// The guards of the time loop: an overlap beyond maxOverlapFraction (pair
// and wall), a particle that leaves the domain and a state that is not a
// number stop the run with a SimulationError that names the particle(s)
// and the likely cause, at the first step where the condition holds.
// The state left at the error is the state of that step, whether the run
// went one step per call or many (within a call the drift of the next step
// is done in the pass of the closing kick, and must not be when the step
// fails): the two runs are compared bit for bit.
#include "TestSupport.hpp"

#include "demLib/Error.hpp"
#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <string>

namespace
{

using demTest::Vec3;

constexpr double D = 0.01;
constexpr double r = 0.5 * D;

std::unique_ptr<dem::System> makeSystem(std::vector<dem::WallParams> walls, double overlapLimit)
{
    dem::SimulationParams sim = demTest::simulation(Vec3::Zero(), 1e-5);
    sim.maxOverlapFraction = overlapLimit;
    sim.domainMin = Vec3::Constant(-0.1);
    sim.domainMax = Vec3::Constant(0.1);
    // soft spheres: an impact at a few m/s overlaps by a quarter of the radius
    return std::make_unique<dem::System>(sim,
        std::vector<dem::MaterialParams>{demTest::material("soft", 1e7, 0.3, 2500)},
        std::vector<dem::GroupParams>{demTest::group("balls", "soft", D)}, walls);
}

struct Stop
{
    std::string message;
    long step = -1;
    double time = 0;
    std::vector<Vec3> x, v;
};

/// Run until the SimulationError, in calls of `chunk` steps.
Stop runToError(dem::System& s, long chunk)
{
    Stop stop;
    try
    {
        for (int call = 0; call < 100000 / chunk; ++call)
        {
            s.step(chunk);
        }
    }
    catch (const dem::SimulationError& e)
    {
        stop.message = e.what();
        stop.step = s.stepCount();
        stop.time = s.time();
        stop.x = s.particles().x;
        stop.v = s.particles().v;
    }
    return stop;
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

bool contains(const std::string& s, const std::string& part)
{
    return s.find(part) != std::string::npos;
}

/// Both runs stop at the same step in the same state; returns the long one.
Stop compareCallSizes(const std::function<std::unique_ptr<dem::System>()>& make)
{
    auto one = make();
    auto many = make();
    const Stop a = runToError(*one, 1);
    const Stop b = runToError(*many, 1000);
    EXPECT_GT(a.step, 0) << "no error was raised";
    EXPECT_EQ(a.step, b.step);
    EXPECT_EQ(a.message, b.message);
    EXPECT_TRUE(sameBits(a.x, b.x)) << "positions at the error differ";
    EXPECT_TRUE(sameBits(a.v, b.v)) << "velocities at the error differ";
    return b;
}

TEST(Guards, pairOverlapBeyondTheLimitStopsAtTheFirstStepAndNamesBothParticles)
{
    const double limit = 0.1;
    const auto make = [&]()
    {
        auto s = makeSystem({}, limit);
        s->addParticle(0, D, Vec3(-r - 1e-4, 0, 0), Vec3(2.5, 0, 0));
        s->addParticle(0, D, Vec3(r + 1e-4, 0, 0), Vec3(-2.5, 0, 0));
        return s;
    };
    const Stop stop = compareCallSizes(make);
    EXPECT_TRUE(contains(stop.message, "overlap of particles 0 (balls) and 1 (balls)")) << stop.message;
    EXPECT_TRUE(contains(stop.message, "maxOverlapFraction 0.1")) << stop.message;
    EXPECT_TRUE(contains(stop.message, "Likely cause")) << stop.message;
    // the overlap of the state left behind is beyond the limit; one step
    // earlier (Hertz: the spheres still approach at ~2.5 m/s, 2.5e-5 m a
    // step) it was not
    const double overlap = D - (stop.x[1] - stop.x[0]).norm();
    EXPECT_GT(overlap / r, limit);
    EXPECT_LT(overlap / r, limit + 2 * 2.5 * 2 * 1e-5 / r);
    // the number in the message is that overlap / radius
    const std::size_t at = stop.message.find(" s is ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_NEAR(std::stod(stop.message.substr(at + 6)), overlap / r, 1e-5);
}

TEST(Guards, wallOverlapBeyondTheLimitStopsAndNamesTheParticle)
{
    const auto make = []()
    {
        auto s = makeSystem({demTest::plane("floor", "soft", Vec3::Zero(), Vec3(0, 0, 1))}, 0.1);
        s->addParticle(0, D, Vec3(0, 0, r + 1e-4), Vec3(0, 0, -4));
        return s;
    };
    const Stop stop = compareCallSizes(make);
    EXPECT_TRUE(contains(stop.message, "overlap of particle 0 (balls) with a wall")) << stop.message;
    EXPECT_GT((r - stop.x[0].z()) / r, 0.1);
}

TEST(Guards, aParticleThatLeavesTheDomainStopsTheRun)
{
    const auto make = []()
    {
        auto s = makeSystem({}, 0.25);
        s->addParticle(0, D, Vec3(0.05, 0, 0), Vec3(3, 0, 0));
        s->addParticle(0, D, Vec3(-0.05, 0, 0));
        return s;
    };
    const Stop stop = compareCallSizes(make);
    EXPECT_TRUE(contains(stop.message, "particle 0 (balls)")) << stop.message;
    EXPECT_TRUE(contains(stop.message, "left the domain")) << stop.message;
    // the first step beyond x = 0.1 m: 0.05 m at 3 m/s, steps of 1e-5 s
    EXPECT_GT(stop.x[0].x(), 0.1);
    EXPECT_LT(stop.x[0].x(), 0.1 + 3 * 1e-5 * 1.000001);
}

TEST(Guards, aStateThatIsNotANumberStopsTheRun)
{
    const auto make = []()
    {
        auto s = makeSystem({}, 0.25);
        s->addParticle(0, D, Vec3(0, 0, 0));
        s->addParticle(0, D, Vec3(0.05, 0, 0));
        s->step(3);
        s->particles().externalForce[1] = Vec3(0, std::nan(""), 0);
        return s;
    };
    const Stop stop = compareCallSizes(make);
    EXPECT_TRUE(contains(stop.message, "particle 1 (balls)")) << stop.message;
    EXPECT_TRUE(contains(stop.message, "not a number")) << stop.message;
}

} // namespace
