// Spatial sorting (SimulationParams::spatialSortFrom): at each neighbour-list
// rebuild the particles are reordered along a Morton curve. The reordering
// moves every per-particle quantity and the contact history with its
// particle, so a sorted run follows the run kept in insertion order: the
// only change is the order in which the pair forces of a particle are
// summed (round-off, 1e-16 relative per step, amplified by the contacts of
// a dense pack). A particle or a contact history left behind by the
// reordering would be off by its whole displacement (1e-3 to 1e-2 of a
// diameter over the run), a lost tangential spring by its stretch. Also:
// particles added after a build, removals (exit plane) in between, and
// 1 and 2 threads equal bit for bit with sorting on; in a frozen bed, the
// fines sorted after the packing, which keeps its places.
#include "TestSupport.hpp"

#include "demLib/Error.hpp"
#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>

namespace
{

using demTest::Vec3;

constexpr double dMax = 0.012;

std::unique_ptr<dem::System> pack(long sortFrom, int threads)
{
    auto sim = demTest::simulation(Vec3(0, 0, -9.81), 0, dem::RollingModel::constantTorque);
    sim.spatialSortFrom = sortFrom;
    sim.threads = threads;
    // the fines' impacts on this soft glass reach 0.25 of their radius now
    // and then (a guard, not the subject here)
    sim.maxOverlapFraction = 0.5;
    auto s = demTest::sievedColumn(sim);
    dem::InsertionParams ins;
    ins.group = "packing";
    ins.count = 300;
    ins.seed = 31;
    ins.region.radius = 0.04;
    ins.region.height = 0.2;
    ins.velocity = Vec3(0, 0, -0.5);
    s->insertRandom(ins);
    // fines below the sieve that leave through the exit plane during the run
    ins.group = "fines";
    ins.count = 60;
    ins.seed = 33;
    ins.region.centre = Vec3(0, 0, -0.019);
    ins.region.height = 0.018;
    ins.velocity = Vec3::Zero();
    s->insertRandom(ins);
    return s;
}

/// Fines thrown into the pack between two runs (after a neighbour build).
void addFines(dem::System& s)
{
    dem::InsertionParams ins;
    ins.group = "fines";
    ins.count = 150;
    ins.seed = 32;
    ins.region.radius = 0.04;
    ins.region.centre = Vec3(0, 0, 0.08);
    ins.region.height = 0.01;
    ins.velocity = Vec3(0, 0, -0.5);
    s.insertRandom(ins);
}

bool insertionOrder(const dem::Particles& p)
{
    return std::is_sorted(p.id.begin(), p.id.end());
}

struct Difference
{
    double x = 0;
    double v = 0;
    double vMax = 0;
};

/// Largest differences of position and velocity (spin times 1 cm) of the
/// particles of a and b matched by id; both must hold the same ids.
Difference difference(const dem::System& a, const dem::System& b)
{
    std::map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < b.particles().size(); ++i)
    {
        index[b.particles().id[i]] = i;
    }
    Difference d;
    const auto& pa = a.particles();
    const auto& pb = b.particles();
    EXPECT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        const auto it = index.find(pa.id[i]);
        if (it == index.end())
        {
            ADD_FAILURE() << "particle " << pa.id[i] << " missing";
            continue;
        }
        const std::size_t j = it->second;
        d.x = std::max(d.x, (pa.x[i] - pb.x[j]).norm());
        d.v = std::max({d.v, (pa.v[i] - pb.v[j]).norm(), 0.01 * (pa.omega[i] - pb.omega[j]).norm()});
        d.vMax = std::max(d.vMax, pa.v[i].norm());
    }
    return d;
}

} // namespace

TEST(SpatialSort, SortedRunFollowsTheRunInInsertionOrder)
{
    // A poured pack with fines falling into it, in insertion order, then
    // continued from the same state with and without sorting over a window
    // short enough for the round-off to stay small: this scene is chaotic
    // (a change of one ulp in one coordinate grows to 2e-8 m and 2.5e-3 m/s
    // in these 200 steps, measured), yet the sorted run, whose summation
    // order differs for every particle, stayed within 1e-12 m and 3e-8 m/s.
    auto base = pack(0, 1);
    base->step(2000);
    addFines(*base);
    base->step(4000);
    const std::string path = ::testing::TempDir() + "spatialSortFollows.bin";
    base->writeCheckpoint(path);
    auto sorted = pack(1, 1);
    auto plain = pack(0, 1);
    for (auto* s : {sorted.get(), plain.get()})
    {
        s->readCheckpoint(path);
        s->invalidateNeighbours(); // both rebuild now; the sorted one reorders
    }
    std::remove(path.c_str());
    const long builds0 = sorted->stats().neighbourBuilds;
    sorted->step(200);
    plain->step(200);
    ASSERT_FALSE(insertionOrder(sorted->particles())) << "the particles should have been reordered";
    ASSERT_TRUE(insertionOrder(plain->particles()));
    ASSERT_GE(sorted->stats().neighbourBuilds - builds0, 2)
        << "the window must hold a reordering with contacts carried over";
    ASSERT_GT(sorted->stats().activeContacts, 300u) << "a real test needs many contacts";
    const Difference d = difference(*sorted, *plain);
    EXPECT_LE(d.x, 1e-10) << "largest position difference, m";
    EXPECT_LE(d.v, 1e-5) << "largest velocity difference, m/s (spin x 1 cm)";
}

TEST(SpatialSort, OneAndTwoThreadsGiveTheSameState)
{
    auto one = pack(1, 1);
    auto two = pack(1, 2);
    for (auto* s : {one.get(), two.get()})
    {
        s->step(1500);
        addFines(*s);
        s->step(2500);
    }
    ASSERT_FALSE(insertionOrder(one->particles()));
    const auto& p1 = one->particles();
    const auto& p2 = two->particles();
    ASSERT_EQ(p1.size(), p2.size());
    std::size_t different = 0;
    for (std::size_t i = 0; i < p1.size(); ++i)
    {
        different +=
            (p1.id[i] != p2.id[i] || p1.x[i] != p2.x[i] || p1.v[i] != p2.v[i] || p1.omega[i] != p2.omega[i]) ? 1 : 0;
    }
    EXPECT_EQ(different, 0u) << "particles whose state differs between 1 and 2 threads";
}

TEST(SpatialSort, RestartEqualsContinuation)
{
    auto run = pack(1, 1);
    run->step(1500);
    addFines(*run);
    run->step(1000);
    const std::string path = ::testing::TempDir() + "spatialSortRestart.bin";
    run->writeCheckpoint(path);
    run->step(1500);
    auto restarted = pack(1, 1);
    restarted->readCheckpoint(path);
    restarted->step(1500);
    std::remove(path.c_str());
    ASSERT_FALSE(insertionOrder(run->particles()));
    const auto& a = run->particles();
    const auto& b = restarted->particles();
    ASSERT_EQ(a.size(), b.size());
    std::size_t different = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        different += (a.id[i] != b.id[i] || a.x[i] != b.x[i] || a.v[i] != b.v[i] || a.omega[i] != b.omega[i]) ? 1 : 0;
    }
    EXPECT_EQ(different, 0u) << "particles whose state differs after the restart";
}

/// Every particle found at its index by its id; ids of particles that left
/// or never were not found.
void expectIdViewMatches(const dem::System& s, const std::string& when)
{
    const auto& p = s.particles();
    std::vector<char> present;
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        wrong += s.indexOfId(p.id[i]) == long(i) ? 0 : 1;
        if (p.id[i] >= 0 && p.id[i] < 100000)
        {
            present.resize(std::max(present.size(), std::size_t(p.id[i] + 1)), 0);
            present[std::size_t(p.id[i])] = 1;
        }
    }
    EXPECT_EQ(wrong, 0u) << when << ": particles not found at their index by their id";
    std::size_t ghosts = 0;
    for (std::size_t id = 0; id < present.size() + 10; ++id)
    {
        ghosts += (id >= present.size() || !present[id]) && s.indexOfId(std::int64_t(id)) != -1 ? 1 : 0;
    }
    EXPECT_EQ(ghosts, 0u) << when << ": ids of no particle found";
    EXPECT_EQ(s.indexOfId(-1), -1);
}

TEST(SpatialSort, IndexOfIdFollowsReorderingsRemovalsAndAdditions)
{
    // The view from id to index that a coupling uses to find its particles
    // again after the System reordered (spatial sort) or removed (exit
    // plane) some.
    auto s = pack(1, 1);
    expectIdViewMatches(*s, "inserted");
    const std::size_t n0 = s->particles().size();
    s->step(1500);
    ASSERT_FALSE(insertionOrder(s->particles())) << "the particles should have been reordered";
    ASSERT_LT(s->particles().size(), n0) << "fines should have left";
    expectIdViewMatches(*s, "after reordering and exits");
    addFines(*s);
    expectIdViewMatches(*s, "after an addition");
    // an identifier far beyond the others (given by the caller)
    s->addParticle(1, 0.002, Vec3(0, 0, 0.5), Vec3::Zero(), Vec3::Zero(), 1000000000000LL);
    expectIdViewMatches(*s, "with a large identifier");
    EXPECT_EQ(s->indexOfId(1000000000000LL), long(s->particles().size() - 1));
    EXPECT_EQ(s->indexOfId(999999999999LL), -1);
    s->step(1000);
    expectIdViewMatches(*s, "after more steps");
}

namespace
{

/// Every particle's state by id (position, velocity, spin, radius, group).
struct State
{
    Vec3 x, v, omega;
    double radius;
    int group;
};
std::map<std::int64_t, State> stateById(const dem::Particles& p)
{
    std::map<std::int64_t, State> m;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        m[p.id[i]] = {p.x[i], p.v[i], p.omega[i], p.radius[i], p.group[i]};
    }
    return m;
}

/// The pack poured and then frozen, its fines falling (sorting from sortFrom)
std::unique_ptr<dem::System> frozenPack(long sortFrom)
{
    auto s = pack(sortFrom, 1);
    s->step(15000);
    s->setGroupFrozen(s->groupIndex("packing"), true);
    addFines(*s);
    s->step(2500);
    return s;
}

} // namespace

TEST(SpatialSort, FinesOfAFrozenBedAreSortedAfterItAndThePackingKeepsItsPlaces)
{
    // In a bed whose packing is frozen the moving particles are sorted when
    // an eighth of them are out of order, and lie after the frozen ones:
    // a sort then moves the fines only. Fines added in a random order
    // after the others force one; every particle keeps its whole state
    // through it, and the frozen ones their places.
    auto s = frozenPack(1);
    const auto& p = s->particles();
    const std::size_t frozen = s->count(s->groupIndex("packing"));
    ASSERT_GT(frozen, 0u);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        ASSERT_EQ(p.group[i] == s->groupIndex("packing"), i < frozen)
            << "the frozen particles should come first; index " << i;
    }
    addFines(*s);
    const std::vector<std::int64_t> before(p.id.begin(), p.id.end());
    const auto states = stateById(p);
    s->invalidateNeighbours();
    s->step(0); // the list made again (and the sort), no motion
    ASSERT_EQ(p.size(), before.size());
    EXPECT_TRUE(std::equal(before.begin(), before.begin() + std::ptrdiff_t(frozen), p.id.begin()))
        << "the frozen particles should have kept their places";
    EXPECT_FALSE(std::equal(before.begin(), before.end(), p.id.begin()))
        << "the fines added out of order should have been sorted";
    std::size_t changed = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const auto it = states.find(p.id[i]);
        ASSERT_NE(it, states.end()) << "particle " << p.id[i] << " not there before";
        const State& b = it->second;
        changed += (b.x != p.x[i] || b.v != p.v[i] || b.omega != p.omega[i] || b.radius != p.radius[i]
                       || b.group != p.group[i])
                       ? 1
                       : 0;
    }
    EXPECT_EQ(changed, 0u) << "particles whose state changed in the sort";
    expectIdViewMatches(*s, "after the fines' sort");
}

TEST(SpatialSort, FinesSortedInAFrozenBedFollowTheRunInInsertionOrder)
{
    // The frozen pack with its fines falling, continued from the same state
    // with and without sorting: the sorted run reorders its fines (after
    // the frozen packing, which keeps its places) as they fall, their
    // contact and wall histories with them; only the order of the sums
    // differs.
    auto base = frozenPack(0);
    const std::string path = ::testing::TempDir() + "spatialSortFrozen.bin";
    base->writeCheckpoint(path);
    auto sorted = pack(1, 1);
    auto plain = pack(0, 1);
    for (auto* s : {sorted.get(), plain.get()})
    {
        s->readCheckpoint(path);
        s->invalidateNeighbours();
    }
    std::remove(path.c_str());
    sorted->step(1);
    plain->step(1);
    const std::vector<std::int64_t> first(sorted->particles().id.begin(), sorted->particles().id.end());
    // in chunks, the contacts of the fines counted as they go
    std::size_t contacts = 0;
    for (int c = 0; c < 20; ++c)
    {
        sorted->step(100);
        plain->step(100);
        contacts += sorted->stats().activeContacts + sorted->stats().wallContacts;
    }
    const auto& p = sorted->particles();
    ASSERT_TRUE(insertionOrder(plain->particles()));
    // the order after the first step of those still there (fines leave
    // through the exit plane below the sieve)
    std::vector<std::int64_t> stayed;
    for (std::int64_t id : first)
    {
        stayed.push_back(sorted->indexOfId(id) >= 0 ? id : -1);
    }
    stayed.erase(std::remove(stayed.begin(), stayed.end(), std::int64_t(-1)), stayed.end());
    ASSERT_EQ(p.size(), stayed.size());
    EXPECT_FALSE(std::equal(stayed.begin(), stayed.end(), p.id.begin()))
        << "the fines should have been sorted again in the window";
    ASSERT_GT(contacts, 100u) << "a real test needs contacts (summed over 20 samples)";
    const Difference d = difference(*sorted, *plain);
    EXPECT_LE(d.x, 1e-10) << "largest position difference, m";
    EXPECT_LE(d.v, 1e-5) << "largest velocity difference, m/s (spin x 1 cm)";
}

TEST(SpatialSort, NegativeThresholdIsRefused)
{
    auto sim = demTest::simulation(Vec3(0, 0, -9.81), 0, dem::RollingModel::constantTorque);
    sim.spatialSortFrom = -1;
    EXPECT_THROW(dem::System(sim, {demTest::material("glass", 1e7, 0.3, 2500, 0.4, 5e-4, 0.3)},
                     {demTest::group("fines", "glass", 0.002)}, {}),
        dem::ParameterError);
}
