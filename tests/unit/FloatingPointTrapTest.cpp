// OpenFOAM runs with floating-point traps on (FOAM_SIGFPE: division by zero,
// invalid operation and overflow raise SIGFPE). demLib's vectorised contact
// kernel evaluates both sides of its selects in every lane, so it must mask
// the exceptions itself and leave the caller's traps and flags as they were.
// A frictional, damped pack with fines, both rolling models, is stepped with
// the traps enabled: the test process dies with SIGFPE if a lane traps, no
// invalid/divide-by-zero flag may be left raised on return, and the run is
// the same as without traps, bit for bit (masking the exceptions must not
// change a result: same positions, velocities, spins and time).
#include "TestSupport.hpp"

#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <memory>

namespace
{

using demTest::Vec3;

std::unique_ptr<dem::System> pack(dem::RollingModel rolling)
{
    auto sim = demTest::simulation(Vec3(0, 0, -9.81), 0, rolling);
    sim.threads = 1;
    dem::GroupParams packing = demTest::group("packing", "glass", 0);
    packing.diameterMin = 0.008;
    packing.diameterMax = 0.012;
    dem::WallParams column;
    column.name = "column";
    column.type = dem::WallType::cylinder;
    column.material = "glass";
    column.radius = 0.03;
    auto floor = demTest::plane("floor", "glass", Vec3::Zero(), Vec3(0, 0, 1));
    auto s = std::make_unique<dem::System>(sim,
        std::vector<dem::MaterialParams>{demTest::material("glass", 1e7, 0.3, 2500, 0.4, 5e-4, 0.3)},
        std::vector<dem::GroupParams>{packing, demTest::group("fines", "glass", 0.002)},
        std::vector<dem::WallParams>{floor, column}, dem::ExitParams{});
    dem::InsertionParams ins;
    ins.group = "packing";
    ins.count = 120;
    ins.seed = 5;
    ins.region.radius = 0.03;
    ins.region.height = 0.2;
    ins.region.centre = Vec3(0, 0, 0.1);
    s->insertRandom(ins);
    ins.group = "fines";
    ins.count = 100;
    ins.seed = 6;
    ins.region.centre = Vec3(0, 0, 0.22);
    ins.region.height = 0.01;
    ins.velocity = Vec3(0, 0, -1.0); // thrown into the falling packing
    s->insertRandom(ins);
    return s;
}

class FloatingPointTraps : public ::testing::TestWithParam<std::string>
{
};

} // namespace

TEST_P(FloatingPointTraps, PackSettlesWithTrapsOnAsWithoutAndLeavesNoFlagRaised)
{
#if defined(__GLIBC__)
    const dem::RollingModel rolling = dem::rollingModelFromName(GetParam(), "rollingModel");
    const long steps = 9000; // 0.156 s: the pack lands on the floor at 0.14 s, fines thrown in
    auto free = pack(rolling);
    free->step(steps);
    auto s = pack(rolling);
    std::feclearexcept(FE_ALL_EXCEPT);
    feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
    s->step(steps);
    const bool invalid = std::fetestexcept(FE_INVALID) != 0;
    const bool divByZero = std::fetestexcept(FE_DIVBYZERO) != 0;
    fedisableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
    EXPECT_FALSE(invalid) << "an invalid-operation flag leaked out of demLib";
    EXPECT_FALSE(divByZero) << "a division-by-zero flag leaked out of demLib";
    // the run did something: the particles move, touch each other and the floor
    EXPECT_GT(free->kineticEnergy(-1), 0.0);
    EXPECT_GT(free->stats().activeContacts, 0u);
    EXPECT_GT(free->stats().wallContacts, 0u);
    EXPECT_EQ(s->time(), free->time());
    const dem::Particles& a = s->particles();
    const dem::Particles& b = free->particles();
    ASSERT_EQ(a.size(), b.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        differ += (a.x[i].array() != b.x[i].array()).any() || (a.v[i].array() != b.v[i].array()).any()
                  || (a.omega[i].array() != b.omega[i].array()).any();
    }
    EXPECT_EQ(differ, 0u) << "particles whose state differs from the run without traps";
#else
    GTEST_SKIP() << "feenableexcept is glibc's";
#endif
}

INSTANTIATE_TEST_SUITE_P(RollingModels, FloatingPointTraps, ::testing::Values("constantTorque", "epsd"));
