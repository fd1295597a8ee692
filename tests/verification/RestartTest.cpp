// Restart equals continuation: a frictional, damped, rolling-resisted pack
// settling in a box is run N steps, checkpointed and run M more; a fresh
// System built from the same parameters and the checkpoint, run M steps,
// must end in the same state, bit for bit (the checkpoint holds the full
// state, contact history included, and the time loop is deterministic).
#include "TestSupport.hpp"

#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

namespace
{

using demTest::Vec3;

struct Case
{
    dem::SimulationParams sim;
    std::vector<dem::MaterialParams> materials;
    std::vector<dem::GroupParams> groups;
    std::vector<dem::WallParams> walls;
    dem::ExitParams exit;

    std::unique_ptr<dem::System> build() const
    {
        return std::make_unique<dem::System>(sim, materials, groups, walls, exit);
    }
};

Case settlingPack(dem::RollingModel rolling)
{
    Case c;
    c.sim = demTest::simulation(Vec3(0, 0, -9.81), 0, rolling); // dt from the Rayleigh time
    c.materials = {demTest::material("glass", 1e7, 0.3, 2500, 0.4, 5e-4, 0.3)};
    dem::GroupParams packing = demTest::group("packing", "glass", 0);
    packing.diameterMin = 0.008;
    packing.diameterMax = 0.012;
    dem::GroupParams fines = demTest::group("fines", "glass", 0.001);
    c.groups = {packing, fines};
    dem::WallParams cyl;
    cyl.name = "column";
    cyl.type = dem::WallType::cylinder;
    cyl.material = "glass";
    cyl.radius = 0.04;
    c.walls = {demTest::plane("sieve", "glass", Vec3::Zero(), Vec3(0, 0, 1)), cyl};
    c.walls[0].groups = {"packing"};
    c.exit.enabled = true;
    c.exit.point = Vec3(0, 0, -0.05);
    c.exit.groups = {"fines"};
    return c;
}

void fill(dem::System& s)
{
    dem::InsertionParams ins;
    ins.group = "packing";
    ins.count = 150;
    ins.seed = 11;
    ins.region.radius = 0.04;
    ins.region.height = 0.1;
    ins.velocity = Vec3(0, 0, -0.5);
    s.insertRandom(ins);
    // fines below the sieve, falling to the exit plane: some leave before
    // the checkpoint, some after
    ins.group = "fines";
    ins.count = 200;
    ins.seed = 12;
    ins.region.centre = Vec3(0, 0, -0.045);
    ins.region.height = 0.045;
    ins.velocity = Vec3::Zero();
    s.insertRandom(ins);
}

void expectSameState(const dem::System& a, const dem::System& b)
{
    EXPECT_EQ(a.time(), b.time());
    EXPECT_EQ(a.stepCount(), b.stepCount());
    ASSERT_EQ(a.particles().size(), b.particles().size());
    const auto& pa = a.particles();
    const auto& pb = b.particles();
    std::size_t different = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        different +=
            (pa.id[i] != pb.id[i] || pa.x[i] != pb.x[i] || pa.v[i] != pb.v[i] || pa.omega[i] != pb.omega[i]) ? 1 : 0;
    }
    EXPECT_EQ(different, 0u) << "particles whose state differs";
    ASSERT_EQ(a.exits().size(), b.exits().size());
    for (std::size_t k = 0; k < a.exits().size(); ++k)
    {
        EXPECT_EQ(a.exits()[k].id, b.exits()[k].id);
        EXPECT_EQ(a.exits()[k].time, b.exits()[k].time);
    }
}

class RestartEqualsContinuation : public ::testing::TestWithParam<std::string>
{
};

} // namespace

TEST_P(RestartEqualsContinuation, BitForBit)
{
    const Case c = settlingPack(dem::rollingModelFromName(GetParam(), "rollingModel"));
    auto run = c.build();
    fill(*run);
    const long n = 8000, m = 4000;
    run->step(n);
    ASSERT_GT(run->stats().activeContacts, 50u) << "the checkpoint must hold contact history";
    const std::string path = ::testing::TempDir() + "restartTest_" + GetParam() + ".bin";
    const std::size_t exitsBefore = run->exits().size();
    run->writeCheckpoint(path);
    run->step(m);
    ASSERT_GT(exitsBefore, 0u) << "some fines should have left before the checkpoint";
    ASSERT_GT(run->exits().size(), exitsBefore) << "and some after it";

    auto restarted = c.build();
    restarted->readCheckpoint(path);
    restarted->step(m);
    expectSameState(*run, *restarted);
    std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(RollingModels, RestartEqualsContinuation, ::testing::Values("constantTorque", "epsd"),
    [](const auto& info) { return info.param; });

// A checkpoint read into a System that has run already, with more particles
// than the checkpoint holds (before the fines left), on two threads: the
// restored run is the continuation, bit for bit (its mobile index, rows and
// the threads' shares made from the restored particles, not the old ones).
TEST(RestartEqualsContinuation, IntoASystemThatHasRunOnTwoThreads)
{
    Case c = settlingPack(dem::RollingModel::constantTorque);
    c.sim.threads = 2;
    auto run = c.build();
    fill(*run);
    const long n = 8000, m = 3000;
    run->step(n);
    const std::string path = ::testing::TempDir() + "restartTestUsed.bin";
    run->writeCheckpoint(path);
    run->step(m);

    auto used = c.build();
    fill(*used);
    used->step(20);
    ASSERT_GT(used->particles().size(), run->particles().size() + m / 1000) << "the checkpoint holds fewer";
    used->readCheckpoint(path);
    used->step(m);
    expectSameState(*run, *used);
    std::remove(path.c_str());
}

namespace
{

/// Number of particles of a whose position, velocity or spin differs (bit
/// for bit) from the particle of b with the same id; compared: how many.
std::size_t differingParticles(const dem::System& a, const dem::System& b, std::size_t& compared)
{
    const auto& pa = a.particles();
    const auto& pb = b.particles();
    std::size_t different = 0;
    compared = 0;
    for (std::size_t i = 0, j = 0; i < pa.size(); ++i)
    {
        while (j < pb.size() && pb.id[j] != pa.id[i])
        {
            ++j;
        }
        if (j == pb.size())
        {
            ADD_FAILURE() << "particle " << pa.id[i] << " missing";
            return pa.size();
        }
        different += (pa.x[i] != pb.x[j] || pa.v[i] != pb.v[j] || pa.omega[i] != pb.omega[j]) ? 1 : 0;
        ++compared;
    }
    return different;
}

std::vector<char> groupMask(const dem::System& s, int group)
{
    std::vector<char> mask;
    for (int g : s.particles().group)
    {
        mask.push_back(g == group ? 1 : 0);
    }
    return mask;
}

} // namespace

TEST(ParticleRemoval, RemovingIsolatedParticlesKeepsTheOthersContactHistory)
{
    // Two identical runs of the settling pack; in one the fines (falling
    // freely below the sieve, touching nothing) are removed, in the other
    // removeParticles is called with nothing to remove. The packing, whose
    // contacts carry tangential and rolling history, must evolve bit for bit
    // the same in both over 3000 more steps: the compaction kept every
    // remaining pair's history with the right pair.
    const Case c = settlingPack(dem::RollingModel::epsd);
    auto a = c.build();
    auto b = c.build();
    fill(*a);
    fill(*b);
    a->step(6000);
    b->step(6000);
    ASSERT_GT(a->stats().activeContacts, 50u);
    ASSERT_GT(a->count(1), 0u) << "some fines must still be falling";
    a->removeParticles(groupMask(*a, 1));
    b->removeParticles(std::vector<char>(b->particles().size(), 0));
    ASSERT_EQ(a->count(1), 0u);
    a->step(3000);
    b->step(3000);
    std::size_t compared = 0;
    EXPECT_EQ(differingParticles(*a, *b, compared), 0u);
    EXPECT_EQ(compared, a->count(0));
}

TEST(ParticleRemoval, RemovingNothingLeavesTheRunUnchanged)
{
    // removeParticles with an all-false mask must not change the run: the
    // next steps equal those of the uninterrupted run bit for bit (a removal
    // must neither recompute the forces at the full-step velocities nor
    // advance the tangential and rolling histories a second time).
    const Case c = settlingPack(dem::RollingModel::epsd);
    auto a = c.build();
    auto b = c.build();
    fill(*a);
    fill(*b);
    a->step(6000);
    b->step(6000);
    a->removeParticles(std::vector<char>(a->particles().size(), 0));
    a->step();
    b->step();
    std::size_t compared = 0;
    EXPECT_EQ(differingParticles(*a, *b, compared), 0u) << "of " << compared;
}
