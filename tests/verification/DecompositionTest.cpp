// The DEM divided among sub-domains (dem::DecomposedSystem, here in threads
// of one process: dem::runInProcess) against the serial run of the same
// scene: the frictional, damped pour of ThreadIndependenceTest (a packing
// and fines thrown into a sieved column, fines leaving through an exit
// plane), a sliding contact carried across a box boundary, a failure in
// one sub-domain, a restart on another number of sub-domains.
//
// One sub-domain is the serial run bit for bit. With several, the pair
// forces on a particle are added in another order, so the runs part at
// round-off and the difference grows as the contacts amplify it; the
// measure of that growth is the serial run against itself with every
// position moved by one unit in the last place at the start: a decomposed
// run may differ from the serial one by no more than 100 times that (and
// by no more than 1e-9 of a diameter over the 2000 steps of the test).
#include "DividedRuns.hpp"
#include "TestSupport.hpp"

#include "demLib/Decomposition.hpp"
#include "demLib/Error.hpp"
#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <string>

namespace
{

using demTest::Vec3;

std::unique_ptr<dem::System> column()
{
    return demTest::sievedColumn(demTest::simulation(Vec3(0, 0, -9.81), 0, dem::RollingModel::epsd));
}

std::unique_ptr<dem::System> pour()
{
    return demTest::dividedPour();
}

using State = demTest::ParticleState;

std::map<std::int64_t, State> byId(const dem::Particles& p)
{
    return demTest::stateById(p);
}

/// Largest position difference (m) and velocity difference (m/s, spins
/// times 1 cm) over the particles of both; +inf if the sets differ.
std::pair<double, double> difference(const std::map<std::int64_t, State>& a, const std::map<std::int64_t, State>& b)
{
    if (a.size() != b.size())
    {
        return {INFINITY, INFINITY};
    }
    double dx = 0, dv = 0;
    for (const auto& [id, s] : a)
    {
        const auto it = b.find(id);
        if (it == b.end())
        {
            return {INFINITY, INFINITY};
        }
        dx = std::max(dx, (s.x - it->second.x).norm());
        dv = std::max({dv, (s.v - it->second.v).norm(), 0.01 * (s.w - it->second.w).norm()});
    }
    return {dx, dv};
}

/// The decomposed run of a scene on n sub-domains: the state of every
/// particle and the exits, after steps.
struct DecomposedResult
{
    std::map<std::int64_t, State> state;
    std::size_t exits = 0;
    std::vector<dem::DecompositionStats> stats;
};

DecomposedResult runDecomposed(
    int n, long steps, const std::function<std::unique_ptr<dem::System>()>& scene, double slackSkins = 0)
{
    DecomposedResult result;
    result.stats.resize(static_cast<std::size_t>(n));
    std::mutex m;
    dem::runInProcess(n,
        [&](dem::Communicator& comm)
        {
            auto serial = scene();
            dem::DecomposedSystem d(comm, *serial);
            if (slackSkins > 0)
            {
                d.setSlack(slackSkins);
            }
            serial.reset();
            d.step(steps);
            const dem::Particles all = d.gather();
            const auto exits = d.gatherExits();
            std::lock_guard<std::mutex> lock(m);
            result.stats[std::size_t(comm.rank())] = d.stats();
            if (comm.rank() == 0)
            {
                result.state = byId(all);
                result.exits = exits.size();
            }
        });
    return result;
}

/// Each sub-domain's listed pairs (ids; not those of two ghosts) and own
/// particles when scene is divided among n, and the skin.
struct ListedPairs
{
    std::vector<std::set<std::pair<std::int64_t, std::int64_t>>> listed;
    std::vector<std::set<std::int64_t>> own;
    double skin = 0;
};

ListedPairs listedPairs(int n, const dem::System& scene)
{
    ListedPairs r;
    r.listed.resize(static_cast<std::size_t>(n));
    r.own.resize(static_cast<std::size_t>(n));
    std::mutex m;
    dem::runInProcess(n,
        [&](dem::Communicator& comm)
        {
            dem::DecomposedSystem d(comm, scene);
            const auto pairs = d.ownPairs();
            std::lock_guard<std::mutex> lock(m);
            r.listed[std::size_t(comm.rank())].insert(pairs.begin(), pairs.end());
            for (std::size_t i = 0; i < d.local().particles().size(); ++i)
            {
                if (!d.isGhost(i))
                {
                    r.own[std::size_t(comm.rank())].insert(d.local().particles().id[i]);
                }
            }
            r.skin = d.local().skin();
        });
    return r;
}

} // namespace

TEST(Decomposition, OneSubdomainIsTheSerialRunBitForBit)
{
    const long steps = 2000;
    auto serial = pour();
    serial->step(steps);
    ASSERT_GT(serial->exits().size(), 0u);
    const DecomposedResult one = runDecomposed(1, steps, [] { return pour(); });
    const auto ref = byId(serial->particles());
    ASSERT_EQ(one.state.size(), ref.size());
    EXPECT_EQ(one.exits, serial->exits().size());
    for (const auto& [id, s] : ref)
    {
        const State& d = one.state.at(id);
        for (int c = 0; c < 3; ++c)
        {
            ASSERT_EQ(d.x[c], s.x[c]) << "particle " << id;
            ASSERT_EQ(d.v[c], s.v[c]) << "particle " << id;
            ASSERT_EQ(d.w[c], s.w[c]) << "particle " << id;
        }
    }
}

TEST(Decomposition, TwoThreeAndFourSubdomainsFollowTheSerialRunWithinRoundOffGrowth)
{
    const long steps = 4000;
    auto serial = pour();
    serial->step(steps);
    ASSERT_GT(serial->stats().activeContacts, 10u) << "a real test needs contacts";
    std::printf("serial: %zu particles, %zu contacts, %zu exits\n", serial->particles().size(),
        serial->stats().activeContacts, serial->exits().size());
    const auto ref = byId(serial->particles());
    // the growth of round-off: every position one ulp off at the start
    auto nudged = pour();
    for (auto& x : nudged->particles().x)
    {
        x.x() = std::nextafter(x.x(), 1.0);
    }
    nudged->invalidateNeighbours();
    nudged->step(steps);
    const auto [growthX, growthV] = difference(byId(nudged->particles()), ref);
    std::printf("serial against serial one ulp off: dx %.3g m, dv %.3g m/s\n", growthX, growthV);
    double vMax = 0;
    for (const auto& [id, s] : ref)
    {
        vMax = std::max(vMax, s.v.norm());
    }
    const double d = 0.002; // the fines' diameter
    // 2, 3, 4 sub-domains, and 2 with a slack of two skins (an own particle
    // that far outside its box before it changes owner; ghosts held as much
    // farther)
    for (const auto& [n, slack] : {std::pair{2, 0.0}, {3, 0.0}, {4, 0.0}, {2, 2.0}})
    {
        const DecomposedResult r = runDecomposed(
            n, steps, [] { return pour(); }, slack);
        const auto [dx, dv] = difference(r.state, ref);
        std::size_t ghosts = 0;
        long rebuilds = 0;
        std::size_t fewest = SIZE_MAX;
        for (const auto& s : r.stats)
        {
            ghosts += s.ghosts;
            rebuilds = std::max(rebuilds, s.redistributions);
            fewest = std::min(fewest, s.redistributionMessages);
        }
        std::printf("%d sub-domains, slack %g skins: dx %.3g m, dv %.3g m/s; %zu ghosts in all, %ld "
                    "redistributions, a rank's fewest messages in them %zu\n",
            n, slack, dx, dv, ghosts, rebuilds, fewest);

        EXPECT_GT(ghosts, 0u) << n << " sub-domains";
        EXPECT_EQ(r.exits, serial->exits().size()) << n << " sub-domains";
        EXPECT_LE(dx, std::max(100 * growthX, 1e-15 * d)) << n << " sub-domains";
        EXPECT_LE(dx, 1e-9 * d) << n << " sub-domains";
        EXPECT_LE(dv, std::max(100 * growthV, 1e-15 * vMax)) << n << " sub-domains";
    }
}

// Four slabs of the column along its axis: a redistribution sends to the
// ranks whose boxes are near (the next slab) only, and the run follows the
// serial one as the bisection's boxes do.
TEST(Decomposition, RedistributionsGoToTheNearRanksOnly)
{
    const long steps = 3000;
    auto serial = pour();
    serial->step(steps);
    const auto ref = byId(serial->particles());
    std::vector<dem::DecompositionStats> stats(4);
    std::map<std::int64_t, State> state;
    std::mutex m;
    dem::runInProcess(4,
        [&](dem::Communicator& comm)
        {
            auto s = pour();
            const dem::Bisection slabs =
                dem::Bisection::slabs(2, {0.0, 0.06, 0.12}, s->simulation().domainMin, s->simulation().domainMax);
            dem::DecomposedSystem d(comm, *s, slabs);
            d.setRebalanceRatio(0); // the slabs kept
            s.reset();
            d.step(steps);
            const dem::Particles all = d.gather();
            std::lock_guard<std::mutex> lock(m);
            stats[std::size_t(comm.rank())] = d.stats();
            if (comm.rank() == 0)
            {
                state = byId(all);
            }
        });
    const auto [dx, dv] = difference(state, ref);
    std::printf("4 slabs: dx %.3g m, dv %.3g m/s; redistributions %ld, messages of the lowest slab %zu\n", dx, dv,
        stats[0].redistributions, stats[0].redistributionMessages);
    EXPECT_LE(dx, 1e-9 * 0.002);
    ASSERT_GT(stats[0].redistributions, 10);
    // the lowest slab's only near rank is the one above it
    EXPECT_EQ(stats[0].redistributionMessages, std::size_t(stats[0].redistributions));
    EXPECT_EQ(stats[3].redistributionMessages, std::size_t(stats[3].redistributions));
    EXPECT_EQ(stats[1].redistributionMessages, std::size_t(2 * stats[1].redistributions));
}

// The exit plane across both boxes: a layer of fines at rest on a square
// grid (4 mm apart, the column cut along its axis between two rows) falls
// through the exit plane in one step, so that each half has own fines
// leaving and, near the cut, ghosts of the other half's below the plane.
// Each exit is recorded once, by the particle's owner, and the exits are
// the serial run's (the same ids, the same times).
TEST(Decomposition, FinesLeavingNearTheCutAreRecordedOnceByTheirOwner)
{
    const auto layer = []
    {
        auto s = demTest::sievedColumnOf(demTest::simulation(Vec3(0, 0, -9.81), 0, dem::RollingModel::epsd),
            {demTest::sievedColumnPacking(), demTest::group("fines", "glass", 0.002)}, {"fines"});
        for (int a = 0; a < 16; ++a)
        {
            for (int b = 0; b < 16; ++b)
            {
                const Vec3 x(-0.03 + 0.004 * a, -0.03 + 0.004 * b, -0.01);
                if (x.head<2>().norm() < 0.035)
                {
                    s->addParticle(1, 0.002, x);
                }
            }
        }
        return s;
    };
    // 0.045 s of free fall to the plane 1 cm below
    auto serial = layer();
    const long steps = long(std::ceil(0.06 / serial->timeStep()));
    const std::size_t fines = serial->particles().size();
    serial->step(steps);
    ASSERT_EQ(serial->exits().size(), fines) << "every fine leaves";
    std::map<std::int64_t, double> ref;
    for (const dem::ExitEvent& e : serial->exits())
    {
        ref[e.id] = e.time;
    }
    std::vector<dem::ExitEvent> exits;
    dem::runInProcess(2,
        [&](dem::Communicator& comm)
        {
            auto s = layer();
            const dem::Bisection halves =
                dem::Bisection::slabs(0, {0.0}, s->simulation().domainMin, s->simulation().domainMax);
            dem::DecomposedSystem d(comm, *s, halves);
            s.reset();
            d.step(steps);
            const auto all = d.gatherExits();
            if (comm.rank() == 0)
            {
                exits = all;
            }
        });
    std::map<std::int64_t, int> times;
    for (const dem::ExitEvent& e : exits)
    {
        ++times[e.id];
    }
    std::size_t twice = 0;
    for (const auto& [id, k] : times)
    {
        twice += k > 1 ? 1 : 0;
    }
    std::printf("serial: %zu fines, %zu exits; 2 halves: %zu exits of %zu fines, %zu recorded more than once\n", fines,
        ref.size(), exits.size(), times.size(), twice);
    EXPECT_EQ(twice, 0u);
    EXPECT_EQ(exits.size(), ref.size());
    for (const dem::ExitEvent& e : exits)
    {
        ASSERT_EQ(ref.count(e.id), 1u) << "particle " << e.id << " left the divided run only";
        EXPECT_EQ(e.time, ref.at(e.id)) << "particle " << e.id;
    }
}

// Every pair of particles closer than r_i + r_j + skin (but two frozen) is
// in the neighbour list of the sub-domain that owns either, whichever box
// the other is in: the sets of pairs of each sub-domain's own particles
// equal those of a search over all pairs.
TEST(Decomposition, EveryPairWithinReachIsListedWhereEitherParticleIsOwned)
{
    auto settled = pour();
    settled->step(3000); // a dense bed with fines in it
    const dem::Particles& p = settled->particles();
    for (int n : {2, 4})
    {
        const ListedPairs lp = listedPairs(n, *settled);
        const auto& listed = lp.listed;
        const auto& own = lp.own;
        const double skin = lp.skin;
        ASSERT_GT(skin, 0);
        std::size_t owned = 0;
        for (const auto& o : own)
        {
            owned += o.size();
        }
        ASSERT_EQ(owned, p.size()) << "every particle owned once";
        std::vector<std::set<std::pair<std::int64_t, std::int64_t>>> expected(static_cast<std::size_t>(n));
        std::size_t crossing = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            for (std::size_t j = i + 1; j < p.size(); ++j)
            {
                const double cut = p.radius[i] + p.radius[j] + skin;
                if ((p.x[j] - p.x[i]).squaredNorm() >= cut * cut)
                {
                    continue;
                }
                const auto pair = std::make_pair(std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]));
                int owners = 0;
                for (int r = 0; r < n; ++r)
                {
                    if (own[std::size_t(r)].count(p.id[i]) || own[std::size_t(r)].count(p.id[j]))
                    {
                        expected[std::size_t(r)].insert(pair);
                        ++owners;
                    }
                }
                crossing += owners == 2 ? 1 : 0;
            }
        }
        EXPECT_GT(crossing, 10u) << "pairs across a box boundary, " << n << " sub-domains";
        for (int r = 0; r < n; ++r)
        {
            EXPECT_EQ(listed[std::size_t(r)], expected[std::size_t(r)]) << "sub-domain " << r << " of " << n;
        }
    }
}

TEST(Decomposition, InAFrozenBedTheFinesPairsAreListedWhereTheirFineIsOwned)
{
    // A frozen lattice of 10 mm spheres with 400 fines of 1 mm in its pores,
    // most of them against a packing sphere, in clusters: the fines (one
    // size class) are paired from their candidates. A sub-domain lists a
    // fine's pair with a packing sphere (within half the skin) where the
    // fine is its own, and a pair of fines (within the skin) where either
    // fine is; a ghost of a fine is never paired with the packing there.
    auto sim = demTest::simulation(Vec3::Zero(), 1e-6);
    auto settled = std::make_unique<dem::System>(sim,
        std::vector<dem::MaterialParams>{demTest::material("m", 1e7, 0.3, 2500, 0.3, 0, 0.3)},
        std::vector<dem::GroupParams>{demTest::group("packing", "m", 0.01), demTest::group("fines", "m", 0.001)},
        std::vector<dem::WallParams>{});
    const int lattice = 6;
    const double spacing = 0.0099;
    demTest::addFrozenLattice(*settled, lattice, 0.01, spacing);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> gauss;
    const dem::Particles& q = settled->particles();
    std::size_t fines = 0;
    while (fines < 400)
    {
        // against a packing sphere (an overlap of a twentieth of the fine's
        // radius), or within a diameter of the last fine
        Vec3 x;
        if (fines % 2 == 0)
        {
            const std::size_t j = std::size_t(u(rng) * lattice * lattice * lattice);
            x = q.x[j] + (0.0055 - 0.000025) * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
        }
        else
        {
            x = q.x.back() + 0.001 * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
        }
        bool ok = true;
        for (std::size_t j = 0; j < q.size() && ok; ++j)
        {
            ok = q.radius[j] + 0.0005 - (x - q.x[j]).norm() < 0.1 * 0.0005;
        }
        if (ok)
        {
            settled->addParticle(1, 0.001, x);
            ++fines;
        }
    }
    const dem::Particles& p = settled->particles();
    for (int n : {2, 4})
    {
        const ListedPairs lp = listedPairs(n, *settled);
        const auto& listed = lp.listed;
        const auto& own = lp.own;
        const double skin = lp.skin;
        ASSERT_GT(skin, 0);
        std::vector<std::set<std::pair<std::int64_t, std::int64_t>>> expected(static_cast<std::size_t>(n));
        std::size_t withPacking = 0;
        std::size_t crossing = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            for (std::size_t j = i + 1; j < p.size(); ++j)
            {
                const bool fineI = p.group[i] != 0;
                const bool fineJ = p.group[j] != 0;
                if (!fineI && !fineJ)
                {
                    continue;
                }
                const double cut = p.radius[i] + p.radius[j] + (fineI && fineJ ? skin : 0.5 * skin);
                if ((p.x[j] - p.x[i]).squaredNorm() >= cut * cut)
                {
                    continue;
                }
                const auto pair = std::make_pair(std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]));
                int where = 0;
                for (int r = 0; r < n; ++r)
                {
                    const bool ownI = own[std::size_t(r)].count(p.id[i]) != 0;
                    const bool ownJ = own[std::size_t(r)].count(p.id[j]) != 0;
                    if ((fineI && ownI) || (fineJ && ownJ))
                    {
                        expected[std::size_t(r)].insert(pair);
                        ++where;
                    }
                    // a packing sphere owned here, its fine a ghost here
                    crossing += (fineI != fineJ && (fineI ? ownJ && !ownI : ownI && !ownJ)) ? 1 : 0;
                }
                withPacking += fineI != fineJ ? 1 : 0;
            }
        }
        EXPECT_GT(withPacking, 150u) << "fines beside the packing, " << n << " sub-domains";
        EXPECT_GT(crossing, 0u) << "fines beside packing spheres of another sub-domain, " << n << " sub-domains";
        for (int r = 0; r < n; ++r)
        {
            EXPECT_EQ(listed[std::size_t(r)], expected[std::size_t(r)]) << "sub-domain " << r << " of " << n;
        }
    }
}

// Two spheres pressed together (a constant force on each towards the
// other) slide over each other (opposite velocities along y) while both
// move along x across the boundary between two slabs; a third slides on a
// floor across it. The tangential and rolling springs of the pair and of
// the wall contact go with the particles to their new owner: the run
// matches the serial one to 1e-12.
TEST(Decomposition, SlidingContactsKeepTheirHistoryAcrossTheBoundary)
{
    const auto scene = []
    {
        auto sim = demTest::simulation(Vec3::Zero(), 0, dem::RollingModel::epsd);
        sim.domainMin = Vec3(-0.05, -0.05, -0.05);
        sim.domainMax = Vec3(0.05, 0.05, 0.05);
        auto floor = demTest::plane("floor", "glass", Vec3(0, 0, -0.01), Vec3(0, 0, 1));
        auto s = std::make_unique<dem::System>(sim,
            std::vector<dem::MaterialParams>{demTest::material("glass", 1e7, 0.3, 2500, 0.4, 5e-4, 0.3)},
            std::vector<dem::GroupParams>{demTest::group("spheres", "glass", 0.002)},
            std::vector<dem::WallParams>{floor});
        const double r = 0.001;
        s->addParticle(0, 2 * r, Vec3(-0.0005, 0, 0.003), Vec3(0.2, 0.02, 0));
        s->addParticle(0, 2 * r, Vec3(-0.0005, 0, 0.003 + 2 * r - 1e-6), Vec3(0.2, -0.02, 0));
        s->addParticle(0, 2 * r, Vec3(-0.0008, 0.004, -0.01 + r - 1e-6), Vec3(0.3, 0, 0));
        dem::Particles& p = s->particles();
        p.externalForce[0] = Vec3(0, 0, 2e-4);
        p.externalForce[1] = Vec3(0, 0, -2e-4);
        p.externalForce[2] = Vec3(0, 0, -2e-4);
        return s;
    };
    const long steps = 1000;
    auto serial = scene();
    serial->step(steps);
    const auto ref = byId(serial->particles());
    // they crossed x = 0, and the pair and the wall contact lasted
    for (const auto& [id, s] : ref)
    {
        ASSERT_GT(s.x.x(), 0.002) << "particle " << id << " crossed the boundary";
    }
    ASSERT_EQ(serial->stats().activeContacts, 1u);
    ASSERT_EQ(serial->stats().wallContacts, 1u);
    std::map<std::int64_t, State> decomposed;
    long redistributions = 0;
    dem::runInProcess(2,
        [&](dem::Communicator& comm)
        {
            auto s = scene();
            const dem::SimulationParams& sim = s->simulation();
            dem::DecomposedSystem d(comm, *s, dem::Bisection::slabs(0, {0.0}, sim.domainMin, sim.domainMax));
            d.setRebalanceRatio(0); // the slabs kept: the particles must cross
            ASSERT_EQ(d.stats().owned, comm.rank() == 0 ? 3u : 0u);
            d.step(steps);
            EXPECT_EQ(d.stats().owned, comm.rank() == 0 ? 0u : 3u);
            const auto all = d.gather();
            if (comm.rank() == 0)
            {
                decomposed = byId(all);
                redistributions = d.stats().redistributions;
            }
        });
    EXPECT_GT(redistributions, 0);
    double vMax = 0;
    for (const auto& [id, s] : ref)
    {
        vMax = std::max(vMax, s.v.norm());
    }
    const auto [dx, dv] = difference(decomposed, ref);
    EXPECT_LE(dx, 1e-12 * 0.002);
    EXPECT_LE(dv, 1e-12 * vMax);
}

// A particle that leaves the domain in one sub-domain stops every one at
// the same step, with the owner's message (no sub-domain left waiting).
TEST(Decomposition, ABadStateInOneSubdomainStopsEveryOne)
{
    const auto scene = []
    {
        auto s = pour();
        // a fine thrown out of the domain's top (z = 1 m) within a few steps
        s->addParticle(1, 0.002, Vec3(0.03, 0.0, 0.999), Vec3(0, 0, 5.0));
        return s;
    };
    std::vector<long> stoppedAt(3, -1);
    try
    {
        dem::runInProcess(3,
            [&](dem::Communicator& comm)
            {
                auto s = scene();
                dem::DecomposedSystem d(comm, *s);
                try
                {
                    d.step(5000);
                }
                catch (const dem::SimulationError&)
                {
                    stoppedAt[std::size_t(comm.rank())] = d.stepCount();
                    throw;
                }
            });
        FAIL() << "the run did not stop";
    }
    catch (const dem::SubdomainStopped& e)
    {
        FAIL() << "the stop was reported, not the cause: " << e.what();
    }
    catch (const dem::SimulationError& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("left the domain"), std::string::npos) << what;
    }
    EXPECT_GT(stoppedAt[0], 0);
    EXPECT_EQ(stoppedAt[0], stoppedAt[1]);
    EXPECT_EQ(stoppedAt[0], stoppedAt[2]);
}

// A decomposed run written at step 1000 (one checkpoint, in the order of
// the ids) and continued serially and on three sub-domains, or gathered
// into a serial system that continues it, follows the uninterrupted
// two-sub-domain run within the round-off bound.
TEST(Decomposition, ACheckpointRestartsOnAnotherNumberOfSubdomains)
{
    const long half = 1000;
    const std::string path = ::testing::TempDir() + "decomposed.ckpt";
    const DecomposedResult whole = runDecomposed(2, 2 * half, [] { return pour(); });
    dem::runInProcess(2,
        [&](dem::Communicator& comm)
        {
            auto s = pour();
            dem::DecomposedSystem d(comm, *s);
            d.step(half);
            d.writeCheckpoint(path);
        });
    const auto fromCheckpoint = [&]
    {
        auto s = column();
        s->readCheckpoint(path);
        return s;
    };
    // the whole state gathered into a serial system on every rank at the
    // same step continues the run as well
    std::unique_ptr<dem::System> gathered;
    dem::runInProcess(2,
        [&](dem::Communicator& comm)
        {
            auto s = pour();
            dem::DecomposedSystem d(comm, *s);
            d.step(half);
            auto view = column();
            d.gatherInto(*view, true);
            if (comm.rank() == 1)
            {
                gathered = std::move(view);
            }
        });
    ASSERT_TRUE(gathered);
    gathered->step(half);
    auto serial = fromCheckpoint();
    EXPECT_EQ(serial->stepCount(), half);
    serial->step(half);
    const DecomposedResult three = runDecomposed(3, half, fromCheckpoint);
    double d = 0.002;
    const auto [dxSerial, dvSerial] = difference(byId(serial->particles()), whole.state);
    const auto [dxThree, dvThree] = difference(three.state, whole.state);
    const auto [dxGathered, dvGathered] = difference(byId(gathered->particles()), whole.state);
    std::printf("restarted serially: dx %.3g m; on 3 sub-domains: dx %.3g m; gathered: dx %.3g m\n", dxSerial, dxThree,
        dxGathered);
    EXPECT_LE(dxGathered, 1e-9 * d);
    EXPECT_LE(dxSerial, 1e-9 * d);
    EXPECT_LE(dxThree, 1e-9 * d);
    std::remove(path.c_str());
}

// Energy conservation without dissipation (the scene of
// EnergyConservationTest: 150 elastic, frictionless spheres of 8-12 mm
// bouncing under gravity in a closed box, dt = t_c/50) on two sub-domains:
// the total energy, kinetic + potential + Hertz elastic of every contact,
// computed here from the gathered positions, stays within the bounds of
// the serial test (largest deviation 5e-5, drift 1e-5 of the total; the
// bound of velocity Verlet is (dt/t_c)^2 = 4e-4 with all the energy in
// contact), over 0.5 s, with particles crossing the boundary.
TEST(Decomposition, TwoSubdomainsConserveTheEnergyOfAnElasticGas)
{
    constexpr double youngModulus = 5e7, poisson = 0.3, density = 2500, side = 0.1, height = 0.2;
    const Vec3 gravity(0, 0, -9.81);
    const std::vector<dem::WallParams> box{demTest::plane("floor", "elastic", Vec3(0, 0, 0), Vec3(0, 0, 1)),
        demTest::plane("top", "elastic", Vec3(0, 0, height), Vec3(0, 0, -1)),
        demTest::plane("left", "elastic", Vec3(0, 0, 0), Vec3(1, 0, 0)),
        demTest::plane("right", "elastic", Vec3(side, 0, 0), Vec3(-1, 0, 0)),
        demTest::plane("front", "elastic", Vec3(0, 0, 0), Vec3(0, 1, 0)),
        demTest::plane("back", "elastic", Vec3(0, side, 0), Vec3(0, -1, 0))};
    const double eStar = demTest::effectiveModulus(youngModulus, poisson, youngModulus, poisson);
    const auto energy = [&](const dem::Particles& p)
    {
        double e = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double m = p.mass[i];
            const double r = p.radius[i];
            e += 0.5 * m * p.v[i].squaredNorm() + 0.5 * 0.4 * m * r * r * p.omega[i].squaredNorm();
            e -= m * gravity.dot(p.x[i]);
            for (std::size_t j = i + 1; j < p.size(); ++j)
            {
                const double d = r + p.radius[j] - (p.x[j] - p.x[i]).norm();
                e += demTest::hertzEnergy(eStar, r * p.radius[j] / (r + p.radius[j]), d);
            }
            for (const auto& w : box)
            {
                e += demTest::hertzEnergy(eStar, r, r - (p.x[i] - w.point).dot(w.normal));
            }
        }
        return e;
    };
    const auto scene = [&]
    {
        auto mat = demTest::material("elastic", youngModulus, poisson, density, 0.0, 0.0, 0.0);
        dem::GroupParams grains = demTest::group("grains", "elastic", 0);
        grains.diameterMin = 0.008;
        grains.diameterMax = 0.012;
        const double m8 = demTest::sphereMass(0.008, density);
        const double tc = demTest::hertzContactTime(0.5 * m8, 0.002, youngModulus / (2 * (1 - poisson * poisson)), 4.0);
        auto s = std::make_unique<dem::System>(demTest::simulation(gravity, tc / 50),
            std::vector<dem::MaterialParams>{mat}, std::vector<dem::GroupParams>{grains}, box);
        dem::InsertionParams ins;
        ins.group = "grains";
        ins.count = 150;
        ins.region.shape = dem::InsertionRegion::Shape::box;
        ins.region.boxMin = Vec3(0, 0, 0);
        ins.region.boxMax = Vec3(side, side, height);
        ins.seed = 3;
        s->insertRandom(ins);
        std::mt19937_64 rng(5);
        std::normal_distribution<double> gauss(0.0, 0.3);
        for (auto& v : s->particles().v)
        {
            v = Vec3(gauss(rng), gauss(rng), gauss(rng));
        }
        return s;
    };
    std::vector<double> e;
    std::size_t crossed = 0;
    dem::runInProcess(2,
        [&](dem::Communicator& comm)
        {
            auto s = scene();
            const double e0 = energy(s->particles());
            const long steps = long(0.5 / s->timeStep());
            dem::DecomposedSystem d(comm, *s);
            std::vector<int> owner0(s->particles().size());
            for (std::size_t i = 0; i < owner0.size(); ++i)
            {
                owner0[i] = d.division().owner(s->particles().x[i]);
            }
            if (comm.rank() == 0)
            {
                e.push_back(e0);
            }
            const int samples = 100;
            for (int k = 0; k < samples; ++k)
            {
                d.step(steps / samples);
                const dem::Particles all = d.gather();
                if (comm.rank() == 0)
                {
                    e.push_back(energy(all));
                    if (k + 1 == samples)
                    {
                        for (std::size_t i = 0; i < all.size(); ++i)
                        {
                            crossed += d.division().owner(all.x[i]) != owner0[std::size_t(all.id[i])] ? 1 : 0;
                        }
                    }
                }
            }
        });
    ASSERT_EQ(e.size(), 101u);
    double worst = 0;
    for (double x : e)
    {
        worst = std::max(worst, std::abs(x - e[0]) / e[0]);
    }
    double first = 0, last = 0;
    for (int k = 0; k < 10; ++k)
    {
        first += e[std::size_t(1 + k)] / 10;
        last += e[e.size() - 1 - std::size_t(k)] / 10;
    }
    std::printf("two sub-domains: largest energy deviation %.3g, drift %.3g, %zu particles in the other box\n", worst,
        std::abs(last - first) / e[0], crossed);
    EXPECT_GT(crossed, 10u);
    EXPECT_LT(worst, 5e-5) << "largest deviation of the total energy";
    EXPECT_LT(std::abs(last - first) / e[0], 1e-5) << "drift";
}

// The recursive coordinate bisection: every point in exactly one box (the
// one owner() names), the boxes tiling the domain, and the weights of the
// boxes equal to within one point's weight of the mean for 1 to 7 parts,
// with heavy and light points (mobile 1, frozen 0.1) in a column.
TEST(Decomposition, BisectionBalancesTheWeightsAndTilesTheDomain)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vec3 lo(-0.1, -0.1, 0.0), hi(0.1, 0.1, 0.6);
    std::vector<Vec3> x;
    std::vector<double> w;
    for (int i = 0; i < 5000; ++i)
    {
        // a frozen bed below z = 0.3, mobile fines gathered near its bottom
        const bool frozen = i < 3000;
        const double z = frozen ? 0.3 * u(rng) : 0.05 + 0.1 * u(rng);
        x.emplace_back(-0.1 + 0.2 * u(rng), -0.1 + 0.2 * u(rng), z);
        w.push_back(frozen ? 0.1 : 1.0);
    }
    double total = 0;
    for (double v : w)
    {
        total += v;
    }
    for (int parts = 1; parts <= 7; ++parts)
    {
        const dem::Bisection b = dem::Bisection::recursive(x, w, parts, lo, hi);
        ASSERT_EQ(b.parts(), parts);
        std::vector<double> load(static_cast<std::size_t>(parts), 0.0);
        double volume = 0;
        for (const dem::DomainBox& box : b.boxes())
        {
            volume += (box.hi - box.lo).prod();
        }
        EXPECT_NEAR(volume, (hi - lo).prod(), 1e-12) << parts << " parts tile the domain";
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            const int o = b.owner(x[i]);
            ASSERT_GE(o, 0);
            ASSERT_LT(o, parts);
            EXPECT_EQ(b.boxes()[std::size_t(o)].distance(x[i]), 0.0) << "point " << i << " inside its box";
            load[std::size_t(o)] += w[i];
        }
        for (int p = 0; p < parts; ++p)
        {
            // each cut is off by at most one point's weight (1) on either side
            EXPECT_NEAR(load[std::size_t(p)], total / parts, 1.0 * std::ceil(std::log2(double(parts)) + 1))
                << "box " << p << " of " << parts;
        }
    }
    // slabs: the boxes in the order of the cuts
    const dem::Bisection s = dem::Bisection::slabs(2, {0.2, 0.4}, lo, hi);
    ASSERT_EQ(s.parts(), 3);
    EXPECT_EQ(s.owner(Vec3(0, 0, 0.1)), 0);
    EXPECT_EQ(s.owner(Vec3(0, 0, 0.3)), 1);
    EXPECT_EQ(s.owner(Vec3(0, 0, 0.5)), 2);
    EXPECT_THROW(dem::Bisection::slabs(2, {0.4, 0.2}, lo, hi), dem::ParameterError);
}

// Fines falling through a bed cross every cut across gravity and a cut
// along it by their lateral spread only: a box is cut along gravity (its
// longest side across it) unless it is more than four times as tall as
// wide. The furnace sector (0.5 x 0.5 x 1.33 m) is cut into columns, a
// slender column (0.2 x 0.2 x 1 m) into slabs, as is every box without
// gravity (along its longest side).
TEST(Decomposition, BoxesAreCutAlongGravityUnlessFourTimesTallerThanWide)
{
    EXPECT_EQ(dem::Bisection::fallAxisOf(Vec3(0, 0, -9.81)), 2);
    EXPECT_EQ(dem::Bisection::fallAxisOf(Vec3(9.81, 0.5, 0)), 0);
    EXPECT_EQ(dem::Bisection::fallAxisOf(Vec3::Zero()), -1);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto cutAxes = [&](const Vec3& lo, const Vec3& hi, int parts, int fallAxis)
    {
        std::vector<Vec3> x;
        for (int i = 0; i < 4000; ++i)
        {
            x.push_back(lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng))));
        }
        const dem::Bisection b =
            dem::Bisection::recursive(x, std::vector<double>(x.size(), 1.0), parts, lo, hi, fallAxis);
        // the axes along which the boxes are shorter than the domain
        std::array<bool, 3> cut{};
        for (const dem::DomainBox& box : b.boxes())
        {
            for (int a = 0; a < 3; ++a)
            {
                cut[std::size_t(a)] = cut[std::size_t(a)] || (box.hi - box.lo)[a] < (hi - lo)[a] - 1e-12;
            }
        }
        return cut;
    };
    const Vec3 sectorLo(-0.25, -0.25, -0.05), sectorHi(0.25, 0.25, 1.279);
    EXPECT_EQ(cutAxes(sectorLo, sectorHi, 2, 2), (std::array<bool, 3>{true, false, false}));
    EXPECT_EQ(cutAxes(sectorLo, sectorHi, 4, 2), (std::array<bool, 3>{true, true, false}));
    // 4 columns of 0.25 x 0.25 x 1.33 m (5.3 times taller than wide), each then halved in height
    EXPECT_EQ(cutAxes(sectorLo, sectorHi, 8, 2), (std::array<bool, 3>{true, true, true}));
    EXPECT_EQ(cutAxes(sectorLo, sectorHi, 2, -1), (std::array<bool, 3>{false, false, true}));
    // gravity along x: the sector lying on its side is cut along z (its longest side across gravity)
    EXPECT_EQ(
        cutAxes(Vec3(-0.05, -0.25, -0.25), Vec3(1.279, 0.25, 0.25), 2, 0), (std::array<bool, 3>{false, true, false}));
    const Vec3 columnLo(-0.1, -0.1, 0.0), columnHi(0.1, 0.1, 1.0);
    EXPECT_EQ(cutAxes(columnLo, columnHi, 2, 2), (std::array<bool, 3>{false, false, true}));
    EXPECT_THROW(dem::Bisection::recursive({}, {}, 2, columnLo, columnHi, 3), dem::ParameterError);
}

// Particles fed into a divided run (DecomposedSystem::insert, as the
// solver's feed does every gas step) join the sub-domains where they are:
// fines fed every 400 steps into a frozen bed of 200 spheres in the sieved
// column, where beads of 3 mm already fall, some of the fines below the
// sieve to leave through the exit plane (the first feed changes the time
// step and the skin, the fourth the largest radius with three spheres of
// 24 mm: every particle is sent again; the others join the division as it
// is), each sub-domain holding as ghosts the particles within reach of it. The solver's view, gathered after each feed
// (the mobile particles only, or all), holds the whole state. One
// sub-domain is the serial run bit for bit; 2 and 3 follow it within the
// growth of round-off, as the pour without a feed does.
namespace
{

/// sortFrom: the spatial sort from this many particles (the default's 1000
/// is more than the scene has)
std::unique_ptr<dem::System> frozenBedWithBeads(long sortFrom = 1000)
{
    dem::GroupParams packing = demTest::sievedColumnPacking();
    packing.frozen = true;
    dem::SimulationParams sim = demTest::simulation(Vec3(0, 0, -9.81), 0, dem::RollingModel::epsd);
    sim.spatialSortFrom = sortFrom;
    auto s = demTest::sievedColumnOf(sim,
        {packing, demTest::group("fines", "glass", 0.002), demTest::group("beads", "glass", 0.003),
            demTest::group("boulders", "glass", 0.024)},
        {"fines", "beads"});
    dem::InsertionParams ins = demTest::insertSievedColumnPacking(*s, 21);
    ins.group = "beads";
    ins.count = 40;
    ins.seed = 22;
    ins.region.centre = Vec3(0, 0, 0.11);
    ins.region.height = 0.02;
    ins.velocity = Vec3(0, 0, -1.0);
    s->insertRandom(ins);
    return s;
}

/// The fines of feed k: 30 placed at rest in the bed, and 10 below the
/// sieve thrown down at 2 m/s, which leave through the exit plane.
std::size_t feedFines(dem::System& s, int k)
{
    dem::InsertionParams ins;
    ins.group = "fines";
    ins.count = 30;
    ins.seed = 100 + std::uint64_t(k);
    ins.region.radius = 0.04;
    ins.region.centre = Vec3(0, 0, 0.05);
    ins.region.height = 0.1;
    std::size_t fed = std::size_t(s.insertRandom(ins));
    ins.count = 10;
    ins.seed = 200 + std::uint64_t(k);
    ins.region.centre = Vec3(0, 0, -0.01);
    ins.region.height = 0.006;
    ins.velocity = Vec3(0, 0, -2.0);
    fed += std::size_t(s.insertRandom(ins));
    if (k == 3)
    {
        // larger than the packing: every particle sent again
        ins.group = "boulders";
        ins.count = 3;
        ins.seed = 300;
        ins.region.centre = Vec3(0, 0, 0.16);
        ins.region.height = 0.04;
        ins.velocity = Vec3::Zero();
        fed += std::size_t(s.insertRandom(ins));
    }
    return fed;
}

constexpr int feeds = 8;
constexpr long stepsPerFeed = 400;

} // namespace

TEST(Decomposition, FedParticlesJoinTheSubdomainsAndFollowTheSerialRun)
{
    auto serial = frozenBedWithBeads();
    auto nudged = frozenBedWithBeads();
    for (auto& x : nudged->particles().x)
    {
        x.x() = std::nextafter(x.x(), 1.0);
    }
    nudged->invalidateNeighbours();
    for (int k = 0; k < feeds; ++k)
    {
        serial->step(stepsPerFeed);
        nudged->step(stepsPerFeed);
        feedFines(*serial, k);
        feedFines(*nudged, k);
    }
    serial->step(stepsPerFeed);
    nudged->step(stepsPerFeed);
    ASSERT_GT(serial->count(1), std::size_t(feeds * 25)) << "the feeds placed their fines";
    ASSERT_GT(serial->exits().size(), 0u) << "fines left: the view loses them";
    ASSERT_GT(serial->stats().activeContacts, 10u) << "a real test needs contacts";
    std::printf("serial: %zu particles, %zu contacts, %zu exits\n", serial->particles().size(),
        serial->stats().activeContacts, serial->exits().size());
    const auto ref = byId(serial->particles());
    const auto [growthX, growthV] = difference(byId(nudged->particles()), ref);
    ASSERT_LT(growthX, INFINITY) << "the nudged run fed the same particles";
    std::printf("serial against serial one ulp off: dx %.3g m, dv %.3g m/s\n", growthX, growthV);
    double vMax = 0;
    for (const auto& [id, s] : ref)
    {
        vMax = std::max(vMax, s.v.norm());
    }
    const double d = 0.002;
    for (int n : {1, 2, 3})
    {
        DecomposedResult r;
        std::mutex m;
        std::vector<std::size_t> crossings(std::size_t(n), 0);
        dem::runInProcess(n,
            [&](dem::Communicator& comm)
            {
                // the view: the system every rank holds, fed as the solver's is
                auto view = frozenBedWithBeads();
                dem::DecomposedSystem dom(comm, *view);
                for (int k = 0; k < feeds; ++k)
                {
                    dom.step(stepsPerFeed);
                    // the solver's view: the mobile particles only, or all
                    if (k % 2 == 0)
                    {
                        dom.gatherMobileInto(*view);
                    }
                    else
                    {
                        dom.gatherInto(*view, false);
                    }
                    const std::size_t fed = feedFines(*view, k);
                    dom.insert(*view, view->particles().size() - fed);
                    // every partner within r_i + r_j + skin of an own particle
                    // is here, own or a ghost (but two frozen)
                    const dem::System& loc = dom.local();
                    const dem::Particles& all = view->particles();
                    std::map<std::int64_t, std::size_t> here;
                    for (std::size_t i = 0; i < loc.particles().size(); ++i)
                    {
                        here[loc.particles().id[i]] = i;
                    }
                    std::size_t missing = 0, crossing = 0;
                    for (std::size_t i = 0; i < loc.particles().size(); ++i)
                    {
                        if (dom.isGhost(i))
                        {
                            continue;
                        }
                        const Vec3& xi = loc.particles().x[i];
                        const double ri = loc.particles().radius[i];
                        for (std::size_t j = 0; j < all.size(); ++j)
                        {
                            const double cut = ri + all.radius[j] + loc.skin();
                            if (all.id[j] == loc.particles().id[i] || (all.x[j] - xi).squaredNorm() >= cut * cut
                                || (loc.particles().group[i] == 0 && all.group[j] == 0)) // the packing: frozen
                            {
                                continue;
                            }
                            const auto it = here.find(all.id[j]);
                            missing += it == here.end() ? 1 : 0;
                            crossing += it != here.end() && dom.isGhost(it->second) ? 1 : 0;
                        }
                    }
                    EXPECT_EQ(missing, 0u) << "sub-domain " << comm.rank() << " after feed " << k;
                    // and, whatever is near now, every particle owned
                    // elsewhere within its radius + the largest radius + the
                    // skin of this box (a particle of any size may come)
                    const dem::DomainBox& box = dom.division().boxes()[std::size_t(comm.rank())];
                    double rMax = 0;
                    for (double r : all.radius)
                    {
                        rMax = std::max(rMax, r);
                    }
                    std::size_t absent = 0;
                    for (std::size_t j = 0; j < all.size(); ++j)
                    {
                        const auto it = here.find(all.id[j]);
                        const bool ownHere = it != here.end() && !dom.isGhost(it->second);
                        absent +=
                            !ownHere && it == here.end() && box.distance(all.x[j]) < all.radius[j] + rMax + loc.skin()
                                ? 1
                                : 0;
                    }
                    EXPECT_EQ(absent, 0u) << "sub-domain " << comm.rank() << " after feed " << k;
                    crossings[std::size_t(comm.rank())] += crossing;
                }
                dom.step(stepsPerFeed);
                const dem::Particles all = dom.gather();
                const std::size_t exits = dom.gatherExits().size();
                dom.gatherMobileInto(*view);
                std::lock_guard<std::mutex> lock(m);
                if (comm.rank() == 0)
                {
                    r.state = byId(all);
                    r.exits = exits;
                }
                // the view of the mobile gathers is the whole state
                EXPECT_EQ(view->exits().size(), exits) << comm.rank();
                const auto inView = byId(view->particles());
                const auto whole = byId(all);
                EXPECT_EQ(inView.size(), whole.size()) << comm.rank();
                for (const auto& [id, s] : whole)
                {
                    const auto it = inView.find(id);
                    ASSERT_TRUE(it != inView.end()) << "particle " << id << " in the view";
                    EXPECT_EQ(it->second.x, s.x) << "particle " << id;
                    EXPECT_EQ(it->second.v, s.v) << "particle " << id;
                    EXPECT_EQ(it->second.w, s.w) << "particle " << id;
                }
            });
        ASSERT_EQ(r.state.size(), ref.size()) << n << " sub-domains: every fed particle is there once";
        if (n > 1)
        {
            EXPECT_GT(*std::max_element(crossings.begin(), crossings.end()), 10u)
                << n << " sub-domains: pairs with ghosts";
        }
        if (n == 1)
        {
            EXPECT_EQ(r.exits, serial->exits().size());
        }
        const auto [dx, dv] = difference(r.state, ref);
        std::printf("%d sub-domains: dx %.3g m, dv %.3g m/s\n", n, dx, dv);
        if (n == 1)
        {
            EXPECT_EQ(dx, 0.0) << "one sub-domain is the serial run";
            EXPECT_EQ(dv, 0.0) << "one sub-domain is the serial run";
            continue;
        }
        EXPECT_LE(dx, std::max(100 * growthX, 1e-15 * d)) << n << " sub-domains";
        EXPECT_LE(dx, 1e-9 * d) << n << " sub-domains";
        EXPECT_LE(dv, std::max(100 * growthV, 1e-15 * vMax)) << n << " sub-domains";
    }
}

// The coupling sets each particle's external force on the rank that owns
// it only (ownerOf, by id: a mobile particle's sender at the last gather of
// the mobile ones, a frozen one's box, every particle's sender at the last
// gather of all, after which the view is sorted in space; a particle fed
// since: its box's; the solver's gas then
// sends a force to its owner only): the fed frozen bed with beads, forces
// that differ by particle and outer step, every other rank's copy of the
// force set to 1 N (10^4 times a fine's weight). One sub-domain is the
// serial run bit for bit; the run is bit for bit the one whose ranks all
// set every force, on 2 and 3 sub-domains, with
// particles changing owner at the feeds' redistributions (where the forces
// go with them) and in the steps between.
TEST(Decomposition, ForcesSetByTheOwnersAloneDriveTheRunAsForcesSetEverywhere)
{
    const auto force = [](std::int64_t id, int k)
    { return Vec3(0, 1e-5 * double((id + k) % 3 - 1), 2e-5 * double((id + k) % 5 - 2)); };
    constexpr int outerSteps = 2 * feeds;
    constexpr long steps = 200;
    // the serial run: every force set before each outer step; the views of
    // the divided runs are sorted at the rebuild of a gather of all (as
    // the solver's are before an output)
    constexpr long sortFrom = 100;
    auto serial = frozenBedWithBeads(sortFrom);
    for (std::size_t i = 0; i < serial->particles().size(); ++i)
    {
        serial->particles().externalForce[i] = force(serial->particles().id[i], -1);
    }
    serial->step(steps);
    for (int k = 0; k < outerSteps; ++k)
    {
        if (k % 2 == 1)
        {
            feedFines(*serial, k / 2);
        }
        dem::Particles& p = serial->particles();
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            p.externalForce[i] = force(p.id[i], k);
        }
        serial->step(steps);
    }
    const auto ref = byId(serial->particles());
    for (int n : {1, 2, 3})
    {
        std::array<std::map<std::int64_t, State>, 2> result;
        std::array<std::map<std::int64_t, Vec3>, 2> externalForce;
        std::size_t elsewhere = 0;
        for (int ownersOnly : {0, 1})
        {
            std::mutex m;
            dem::runInProcess(n,
                [&](dem::Communicator& comm)
                {
                    auto view = frozenBedWithBeads(sortFrom);
                    // the first division: every rank sets every force (the
                    // owners are not known before it)
                    for (std::size_t i = 0; i < view->particles().size(); ++i)
                    {
                        view->particles().externalForce[i] = force(view->particles().id[i], -1);
                    }
                    dem::DecomposedSystem dom(comm, *view);
                    // particles up to two skins out of their box stay
                    // with their owner until a full redistribution (the
                    // first feed's and the boulders'): many change owner
                    // then
                    dom.setSlack(2.0);
                    dom.step(steps);
                    dom.gatherMobileInto(*view);
                    std::size_t notMine = 0;
                    std::size_t reordered = 0;
                    for (int k = 0; k < outerSteps; ++k)
                    {
                        const std::size_t fed = k % 2 == 1 ? feedFines(*view, k / 2) : 0;
                        dem::Particles& p = view->particles();
                        std::size_t unknown = 0;
                        for (std::size_t i = 0; i < p.size(); ++i)
                        {
                            const int known = dom.ownerOf(p.id[i]);
                            unknown += known < 0 ? 1 : 0;
                            const int owner = known >= 0 ? known : dom.division().owner(p.x[i]);
                            const bool mine = owner == comm.rank();
                            notMine += mine ? 0 : 1;
                            p.externalForce[i] = mine || !ownersOnly ? force(p.id[i], k) : Vec3(0, 0, 1.0);
                        }
                        EXPECT_EQ(unknown, fed) << "an owner for each particle gathered";
                        if (fed > 0)
                        {
                            dom.insert(*view, p.size() - fed);
                        }
                        else
                        {
                            dom.setExternalForces(*view);
                        }
                        dom.step(steps);
                        // the solver's view: the mobile particles, or all
                        // (before an output; ordered by id); the last
                        // outer step's owners from a gather of the mobile
                        // ones (the frozen by their boxes)
                        if (k % 3 == 1)
                        {
                            const std::int64_t first = view->particles().id[0];
                            dom.gatherInto(*view, true);
                            reordered += view->particles().id[0] != first ? 1 : 0;
                        }
                        else
                        {
                            dom.gatherMobileInto(*view);
                        }
                    }
                    const dem::Particles all = dom.gather();
                    std::lock_guard<std::mutex> lock(m);
                    if (comm.rank() == 0)
                    {
                        result[std::size_t(ownersOnly)] = byId(all);
                        for (std::size_t i = 0; i < all.size(); ++i)
                        {
                            externalForce[std::size_t(ownersOnly)][all.id[i]] = all.externalForce[i];
                        }
                    }
                    elsewhere += notMine;
                    EXPECT_GT(reordered, 0u) << "the view sorted by a gather of all";
                });
        }
        ASSERT_GT(result[0].size(), std::size_t(feeds * 30)) << "the feeds placed their fines";
        if (n == 1)
        {
            // one sub-domain is the serial run, the forces of every outer
            // step included
            const auto [dx, dv] = difference(result[1], ref);
            std::printf("1 sub-domain against the serial run: dx %.3g m, dv %.3g m/s\n", dx, dv);
            EXPECT_EQ(dx, 0.0);
            EXPECT_EQ(dv, 0.0);
            continue;
        }
        EXPECT_GT(elsewhere, 1000u) << n << " sub-domains: most forces set on one rank only";
        const auto [dx, dv] = difference(result[1], result[0]);
        std::printf("%d sub-domains, %zu particles: forces set by the owners alone against everywhere: dx %.3g m, dv "
                    "%.3g m/s\n",
            n, result[0].size(), dx, dv);
        EXPECT_EQ(dx, 0.0) << n << " sub-domains";
        EXPECT_EQ(dv, 0.0) << n << " sub-domains";
        // the forces the outputs write (the frozen particles' too: a
        // checkpoint gathers them from their owners)
        EXPECT_TRUE(externalForce[1] == externalForce[0]) << n << " sub-domains";
    }
}
