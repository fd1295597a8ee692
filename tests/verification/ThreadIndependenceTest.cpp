// The result must not depend on the number of OpenMP threads: the same
// frictional, damped pack poured into a column (both rolling models, a sieve,
// a cylinder wall, fines leaving through an exit plane), run with 1 and with
// 2 threads (SimulationParams::threads), ends in the same state. demLib
// gathers the pair forces per particle in a fixed order, so the sums are
// the same whatever the thread count and the states are equal bit for bit;
// the test allows round-off, 1e-12 of a diameter (a reduction in another
// order would give 1e-16 per step, amplified by the contacts over 4000 steps).
#include "TestSupport.hpp"

#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <omp.h>
#include <string>

namespace
{

using demTest::Vec3;

std::unique_ptr<dem::System> pack(int threads, dem::RollingModel rolling)
{
    auto sim = demTest::simulation(Vec3(0, 0, -9.81), 0, rolling);
    sim.threads = threads;
    return demTest::sievedColumnPour(sim);
}

// The same particles in the same order with the same positions, velocities
// and spins, bit for bit.
void expectSameBits(const dem::System& a, const dem::System& b)
{
    const auto& p1 = a.particles();
    const auto& p2 = b.particles();
    ASSERT_EQ(p1.size(), p2.size());
    for (std::size_t i = 0; i < p1.size(); ++i)
    {
        ASSERT_EQ(p1.id[i], p2.id[i]);
        for (int c = 0; c < 3; ++c)
        {
            ASSERT_EQ(p1.x[i][c], p2.x[i][c]) << "particle " << p1.id[i];
            ASSERT_EQ(p1.v[i][c], p2.v[i][c]) << "particle " << p1.id[i];
            ASSERT_EQ(p1.omega[i][c], p2.omega[i][c]) << "particle " << p1.id[i];
        }
    }
}

class ThreadIndependence : public ::testing::TestWithParam<std::string>
{
};

} // namespace

TEST_P(ThreadIndependence, OneAndTwoThreadsGiveTheSameState)
{
    const auto model = dem::rollingModelFromName(GetParam(), "rollingModel");
    auto one = pack(1, model);
    auto two = pack(2, model);
    const long steps = 4000;
    one->step(steps);
    two->step(steps);
    ASSERT_GT(one->stats().activeContacts, 100u) << "a real test needs many contacts";
    ASSERT_EQ(one->particles().size(), two->particles().size());
    ASSERT_GT(one->exits().size(), 0u);
    ASSERT_EQ(one->exits().size(), two->exits().size());
    const auto& p1 = one->particles();
    const auto& p2 = two->particles();
    double dx = 0, dv = 0, vMax = 0;
    for (std::size_t i = 0; i < p1.size(); ++i)
    {
        ASSERT_EQ(p1.id[i], p2.id[i]);
        dx = std::max(dx, (p1.x[i] - p2.x[i]).norm());
        dv = std::max({dv, (p1.v[i] - p2.v[i]).norm(), 0.01 * (p1.omega[i] - p2.omega[i]).norm()});
        vMax = std::max(vMax, p1.v[i].norm());
    }
    EXPECT_LE(dx, 1e-12 * 0.01) << "largest position difference, m";
    EXPECT_LE(dv, 1e-12 * vMax) << "largest velocity difference, m/s";
}

INSTANTIATE_TEST_SUITE_P(RollingModels, ThreadIndependence, ::testing::Values("constantTorque", "epsd"),
    [](const auto& info) { return info.param; });

// A run whose thread count changes between calls of step (what
// simulation.threads 0 does when it times one thread against two) follows
// the run on one thread bit for bit: the count changes the order of no sum,
// and a call cut in two pieces does the same operations.
TEST_P(ThreadIndependence, ThreadCountChangedBetweenStepsLeavesTheTrajectoryBitForBit)
{
    const auto model = dem::rollingModelFromName(GetParam(), "rollingModel");
    auto one = pack(1, model);
    auto changing = pack(1, model);
    const long steps = 4000;
    one->step(steps);
    long done = 0;
    for (int k = 0; done < steps; ++k)
    {
        changing->setThreads(k % 2 == 0 ? 2 : 1);
        EXPECT_EQ(changing->threads(), k % 2 == 0 ? 2 : 1);
        const long piece = std::min(steps - done, 17L + 29 * (k % 3));
        changing->step(piece);
        done += piece;
    }
    ASSERT_GT(one->stats().activeContacts, 100u) << "a real test needs many contacts";
    ASSERT_GT(one->exits().size(), 0u);
    ASSERT_EQ(one->exits().size(), changing->exits().size());
    expectSameBits(*one, *changing);
}

// simulation.threads 0: from dem::measuredThreadsFrom mobile particles on a
// machine of several cores, one thread and the OpenMP maximum are timed
// against each other (dem::ThreadTuner) and the steps split between them;
// the trajectory is that of one thread, bit for bit. Fewer mobile
// particles, or a given count: no measurement.
TEST(MeasuredThreads, TimedChoiceFollowsOneThreadBitForBit)
{
    if (omp_get_max_threads() < 2)
    {
        GTEST_SKIP() << "one core: nothing to choose";
    }
    auto one = pack(1, dem::RollingModel::constantTorque);
    auto measured = pack(0, dem::RollingModel::constantTorque);
    ASSERT_GE(measured->count(-1), dem::measuredThreadsFrom);
    const long steps = 4000;
    one->step(steps);
    for (int k = 0; k < 40; ++k)
    {
        measured->step(steps / 40);
    }
    ASSERT_NE(measured->threadTuner(), nullptr);
    EXPECT_EQ(measured->threadTuner()->stepsOn(0) + measured->threadTuner()->stepsOn(1), steps);
    EXPECT_GT(measured->threadTuner()->stepsOn(1), 0) << "the second thread was never timed";
    EXPECT_EQ(one->threadTuner(), nullptr);
    expectSameBits(*one, *measured);
    auto given = pack(2, dem::RollingModel::constantTorque);
    EXPECT_EQ(given->threads(), 2);
    given->step(10);
    EXPECT_EQ(given->threadTuner(), nullptr);
}

// Fines thrown into a frozen bed (the percolation the study runs): a short
// list of rows, so each thread takes a fixed share of the fines and sums
// their pair forces as they come, and the fines that a lower thread's row
// holds as partners gather theirs after the pair pass. Two and three
// threads (more threads than the 2 cores of a test machine only slow the
// run) follow one thread bit for bit, with fines leaving through the exit.
namespace
{

/// 200 frozen spheres of the sieved column, 300 fines thrown into them at
/// 0.5 m/s and 40 below the sieve leaving through the exit plane.
std::unique_ptr<dem::System> finesInAFrozenBed(int threads, dem::RollingModel model)
{
    auto sim = demTest::simulation(Vec3(0, 0, -9.81), 0, model);
    sim.threads = threads;
    dem::GroupParams packing = demTest::sievedColumnPacking();
    packing.frozen = true;
    auto s = demTest::sievedColumnOf(sim, {packing, demTest::group("fines", "glass", 0.002)}, {"fines"});
    dem::InsertionParams ins = demTest::insertSievedColumnPacking(*s, 31);
    ins.group = "fines";
    ins.count = 300;
    ins.seed = 32;
    ins.velocity = Vec3(0, 0, -0.5);
    s->insertRandom(ins); // among the spheres, thrown down
    ins.count = 40;
    ins.seed = 33;
    ins.region.centre = Vec3(0, 0, -0.01);
    ins.region.height = 0.018;
    ins.velocity = Vec3(0, 0, -1.0);
    s->insertRandom(ins); // below the sieve, leaving
    return s;
}

} // namespace

TEST_P(ThreadIndependence, FinesInAFrozenBedOnTwoAndThreeThreadsFollowOneThreadBitForBit)
{
    const auto model = dem::rollingModelFromName(GetParam(), "rollingModel");
    const auto bed = [&](int threads) { return finesInAFrozenBed(threads, model); };
    auto one = bed(1);
    const long steps = 20000;
    one->step(steps);
    // fines resting on the spheres and on each other at the end
    ASSERT_GT(one->stats().activeContacts, 40u) << "a real test needs contacts";
    ASSERT_GT(one->exits().size(), 0u);
    for (int threads : {2, 3})
    {
        SCOPED_TRACE(threads);
        auto more = bed(threads);
        EXPECT_EQ(more->threads(), threads);
        more->step(steps / 2);
        more->step(steps - steps / 2); // a recorded step between
        ASSERT_EQ(one->exits().size(), more->exits().size());
        expectSameBits(*one, *more);
    }
}

namespace
{

/// body(0) and body(1) in two threads of a parallel region of the caller
/// (a System stepped there gets a team of one); an exception is caught in
/// its thread (it may not leave the region) and fails the test after it.
void inCallersRegion(const std::function<void(int)>& body)
{
    std::string error[2];
#pragma omp parallel num_threads(2)
    {
#pragma omp for schedule(static)
        for (int k = 0; k < 2; ++k)
        {
            try
            {
                body(k);
            }
            catch (const std::exception& e)
            {
                error[k] = e.what();
            }
        }
    }
    for (int k = 0; k < 2; ++k)
    {
        EXPECT_EQ(error[k], "") << "inner run " << k;
    }
}

} // namespace

// A System stepped inside a parallel region of the caller (OpenMP's nested
// regions are off by default: its team has one thread, not the two asked
// for), or under a thread limit: the shares of two threads are taken in
// turn by the one, with the same sums; the state is that of one thread.
TEST(ThreadIndependence, FinesInAFrozenBedInATeamSmallerThanAskedFollowOneThreadBitForBit)
{
    auto one = finesInAFrozenBed(1, dem::RollingModel::constantTorque);
    const long steps = 6000;
    one->step(steps);
    ASSERT_GT(one->exits().size(), 0u);
    std::unique_ptr<dem::System> inner[2];
    inCallersRegion(
        [&](int k)
        {
            inner[k] = finesInAFrozenBed(2, dem::RollingModel::constantTorque);
            inner[k]->step(steps);
        });
    ASSERT_FALSE(HasFailure()) << "an inner run failed";
    for (const auto& s : inner)
    {
        ASSERT_EQ(one->exits().size(), s->exits().size());
        expectSameBits(*one, *s);
    }
}

// Half the steps on the two threads asked for, then the other half in a
// team of one (inside the caller's parallel region): what a thread kept
// from the first half must not reach the second.
TEST(ThreadIndependence, FinesInAFrozenBedWhoseTeamShrinksBetweenStepsFollowOneThreadBitForBit)
{
    auto one = finesInAFrozenBed(1, dem::RollingModel::constantTorque);
    const long steps = 3000;
    one->step(2 * steps);
    ASSERT_GT(one->exits().size(), 0u);
    std::unique_ptr<dem::System> inner[2];
    for (auto& s : inner)
    {
        s = finesInAFrozenBed(2, dem::RollingModel::constantTorque);
        s->step(steps);
    }
    inCallersRegion([&](int k) { inner[k]->step(steps); });
    ASSERT_FALSE(HasFailure()) << "an inner run failed";
    for (const auto& s : inner)
    {
        ASSERT_EQ(one->exits().size(), s->exits().size());
        expectSameBits(*one, *s);
    }
}
