// Neighbour search against brute force: random polydisperse sets (size
// ratio 50) with many overlapping pairs; the contact force on every particle
// from the System equals an O(N^2) sum of the pure contact law
// (dem::contactForce) over all overlapping pairs, and the contact count is
// the brute-force count. No damping and no friction, so that the force is a
// function of the positions only and the brute force needs no history.
#include "TestSupport.hpp"

#include "../../demLib/src/NeighbourList.hpp"

#include "demLib/ContactLaw.hpp"
#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <random>

namespace
{

using demTest::Vec3;

constexpr double youngModulus = 1e7;
constexpr double poisson = 0.3;
constexpr double density = 2500;
constexpr double dMin = 0.0002; // 0.2 mm
constexpr double dMax = 0.01;   // 10 mm: size ratio 50

struct Placement
{
    std::vector<Vec3> x;
    std::vector<double> d;
};

/// n spheres with log-uniform diameters in [dMin, dMax] in a 30 mm cube;
/// 70% placed against an existing sphere with an overlap of up to 0.2 of the
/// smaller radius, no pair overlapping more than that.
Placement randomOverlappingSet(std::size_t n, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> gauss;
    Placement s;
    const double side = 0.03;
    while (s.x.size() < n)
    {
        const double d = dMin * std::pow(dMax / dMin, u(rng));
        Vec3 x;
        if (!s.x.empty() && u(rng) < 0.7)
        {
            const std::size_t j = std::size_t(u(rng) * double(s.x.size())) % s.x.size();
            const Vec3 dir = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
            const double overlap = 0.2 * u(rng) * 0.5 * std::min(d, s.d[j]);
            x = s.x[j] + (0.5 * (d + s.d[j]) - overlap) * dir;
        }
        else
        {
            x = Vec3(u(rng), u(rng), u(rng)) * side;
        }
        bool ok = true;
        for (std::size_t j = 0; j < s.x.size() && ok; ++j)
        {
            const double overlap = 0.5 * (d + s.d[j]) - (x - s.x[j]).norm();
            ok = overlap < 0.2 * 0.5 * std::min(d, s.d[j]);
        }
        if (ok)
        {
            s.x.push_back(x);
            s.d.push_back(d);
        }
    }
    return s;
}

std::unique_ptr<dem::System> systemOf(const Placement& pl, double dt)
{
    auto sim = demTest::simulation(Vec3::Zero(), dt);
    sim.maxOverlapFraction = 0.5;
    auto s = std::make_unique<dem::System>(sim,
        std::vector<dem::MaterialParams>{demTest::material("m", youngModulus, poisson, density, 0, 0, 0)},
        std::vector<dem::GroupParams>{demTest::group("all", "m", dMax)}, std::vector<dem::WallParams>{});
    for (std::size_t i = 0; i < pl.x.size(); ++i)
    {
        s->addParticle(0, pl.d[i], pl.x[i]);
    }
    return s;
}

struct BruteForce
{
    std::vector<Vec3> force;
    std::size_t contacts = 0;
};

/// O(N^2) contact forces from the pure contact law, fresh history.
BruteForce bruteForce(const dem::Particles& p, double dt, const std::vector<char>* frozen = nullptr)
{
    dem::PairConstants c;
    c.eStar = demTest::effectiveModulus(youngModulus, poisson, youngModulus, poisson);
    c.tangentialRatio = (2 - poisson) / (2 * (1 - poisson));
    BruteForce b;
    b.force.assign(p.size(), Vec3::Zero());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        for (std::size_t j = i + 1; j < p.size(); ++j)
        {
            const Vec3 d = p.x[j] - p.x[i];
            const double dist = d.norm();
            const double overlap = p.radius[i] + p.radius[j] - dist;
            if (overlap <= 0 || (frozen != nullptr && (*frozen)[i] && (*frozen)[j]))
            {
                continue;
            }
            ++b.contacts;
            dem::ContactGeometry g;
            g.n = d / dist;
            g.nHalf = g.n; // the velocities are about F/m dt = 0: any normal
            g.overlap = overlap;
            g.rStar = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
            g.mStar = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
            g.vRel = p.v[i] - p.v[j];
            g.omegaRel = Vec3::Zero();
            g.iStar = 0;
            dem::ContactHistory h;
            const Vec3 f = dem::contactForce(g, c, h, dt).force;
            b.force[i] += f;
            b.force[j] -= f;
        }
    }
    return b;
}

/// Largest |F_system - F_brute| over particles, relative to the largest
/// brute-force contact force on that particle's scale (the particle's |F|
/// or, for a particle whose forces cancel, the largest force anywhere * 1e-6).
void expectSameForces(const dem::System& s, double dt, const std::string& what)
{
    const auto& p = s.particles();
    const BruteForce b = bruteForce(p, dt);
    ASSERT_GT(b.contacts, p.size() / 2) << "the test set must have many contacts";
    EXPECT_EQ(s.stats().activeContacts, b.contacts) << what;
    double fMax = 0;
    for (const auto& f : b.force)
    {
        fMax = std::max(fMax, f.norm());
    }
    std::size_t bad = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        // round-off of a sum of a few Hertz forces: 1e-10 relative
        const double scale = std::max(b.force[i].norm(), 1e-6 * fMax);
        if ((p.contactForce[i] - b.force[i]).norm() > 1e-10 * scale)
        {
            ++bad;
            if (bad < 5)
            {
                ADD_FAILURE() << what << ": particle " << i << " (d = " << 2 * p.radius[i] << ") force "
                              << p.contactForce[i].transpose() << ", brute force " << b.force[i].transpose();
            }
        }
    }
    EXPECT_EQ(bad, 0u) << what;
}

} // namespace

TEST(NeighbourSearch, ContactForcesEqualBruteForceAtSizeRatio50)
{
    // One step of 1e-12 s from rest: the positions move by F/m dt^2/2 < 1e-18 m,
    // the System's forces are those of the positions after the step.
    const double dt = 1e-12;
    for (std::uint64_t seed : {1u, 2u})
    {
        const Placement pl = randomOverlappingSet(1500, seed);
        auto s = systemOf(pl, dt);
        s->step();
        expectSameForces(*s, dt, "seed " + std::to_string(seed));
    }
}

TEST(NeighbourSearch, ForcesEqualBruteForceAfterInvalidatedChange)
{
    // Replace positions and sizes by those of another random set (particle
    // data changed from outside), tell the System, and compare again.
    const double dt = 1e-12;
    auto s = systemOf(randomOverlappingSet(1500, 3), dt);
    s->step();
    const Placement other = randomOverlappingSet(1500, 5);
    auto& p = s->particles();
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.x[i] = other.x[i];
        p.radius[i] = 0.5 * other.d[i];
        p.mass[i] = demTest::sphereMass(other.d[i], density);
        p.invMass[i] = 1 / p.mass[i];
        p.invInertia[i] = 1 / (0.4 * p.mass[i] * p.radius[i] * p.radius[i]);
    }
    s->invalidateNeighbours();
    s->step();
    expectSameForces(*s, dt, "after the change");
}

TEST(NeighbourSearch, ForcesEqualBruteForceAfterAutomaticRebuilds)
{
    // All particles translate at 100 m/s along (1, 1, 1)/sqrt(3) for 1000 steps of
    // 1e-9 s: each moves 0.1 mm (several skins of 0.3 dMin) so the list is
    // rebuilt on its own; relative positions change by less than 1e-6 m.
    const double dt = 1e-9;
    const Placement pl = randomOverlappingSet(1500, 4);
    auto s = systemOf(pl, dt);
    for (auto& v : s->particles().v)
    {
        v = Vec3(1, 1, 1).normalized() * 100.0;
    }
    s->step();
    const long builds = s->stats().neighbourBuilds;
    s->step(1000);
    EXPECT_GT(s->stats().neighbourBuilds, builds) << "the list must have been rebuilt";
    expectSameForces(*s, dt, "after translation");
}

TEST(NeighbourSearch, FinesAmongAFrozenPackingMeetTheContactsOfBruteForceOverRebuildsAndRemovals)
{
    // The frozen-bed percolation's search: a frozen lattice of 10 mm spheres
    // (neighbours overlapping, pairs that are not listed) and fines of two
    // sizes (1 and 0.4 mm) thinly spread through it, moving at 2 m/s along
    // (1, 1, 1) for 3000 steps of 1e-7 s (0.6 mm, about ten rebuilds), most
    // of them against a packing sphere at the start, a fifth removed half way. The packing's cells are made once and
    // kept, the fines' cells are the coarse ones of a thin class, the
    // particles are reordered by the spatial sort: the contact force on
    // every fine and the number of contacts are those of brute force over the
    // pairs with a fine.
    const double dt = 1e-7;
    auto sim = demTest::simulation(Vec3::Zero(), dt);
    sim.maxOverlapFraction = 0.5;
    sim.spatialSortFrom = 100;
    dem::System s(sim,
        std::vector<dem::MaterialParams>{demTest::material("m", youngModulus, poisson, density, 0, 0, 0)},
        std::vector<dem::GroupParams>{demTest::group("packing", "m", 0.01), demTest::group("coarse", "m", 0.001),
            demTest::group("fine", "m", 0.0004)},
        std::vector<dem::WallParams>{});
    const int lattice = 6;
    const double spacing = 0.0099;
    demTest::addFrozenLattice(s, lattice, 0.01, spacing);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    const auto& p = s.particles();
    std::size_t fines = 0;
    while (fines < 400)
    {
        const int g = fines % 3 == 0 ? 2 : 1;
        const double d = g == 1 ? 0.001 : 0.0004;
        // most against a packing sphere (an overlap below a tenth of the
        // fine's radius), the others anywhere
        Vec3 x = Vec3(u(rng), u(rng), u(rng)) * (lattice - 1) * spacing;
        if (u(rng) < 0.6)
        {
            const Vec3 dir = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
            const std::size_t j = std::size_t(u(rng) * lattice * lattice * lattice);
            x = p.x[j] + (0.5 * (d + 0.01) - 0.05 * u(rng) * 0.5 * d) * dir;
        }
        bool ok = true;
        for (std::size_t j = 0; j < p.size() && ok; ++j)
        {
            ok = 0.5 * (d + 2 * p.radius[j]) - (x - p.x[j]).norm() < 0.1 * 0.5 * std::min(d, 2 * p.radius[j]);
        }
        if (ok)
        {
            s.addParticle(g, d, x, Vec3(1, 1, 1).normalized() * 2.0);
            ++fines;
        }
    }
    s.step();
    const long builds = s.stats().neighbourBuilds;
    // compared every 100 steps (a fine touches for some 20 steps)
    std::size_t contacts = 0;
    std::size_t bad = 0;
    for (int chunk = 0; chunk < 30; ++chunk)
    {
        if (chunk == 15)
        {
            std::vector<char> remove(p.size(), 0);
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                remove[i] = (p.group[i] != 0 && u(rng) < 0.2) ? 1 : 0;
            }
            s.removeParticles(remove);
        }
        s.step(100);
        std::vector<char> frozen(p.size());
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            frozen[i] = p.group[i] == 0 ? 1 : 0;
        }
        const BruteForce b = bruteForce(p, dt, &frozen);
        contacts += b.contacts;
        EXPECT_EQ(s.stats().activeContacts, b.contacts) << "after " << 100 * (chunk + 1) << " steps";
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (!frozen[i] && (p.contactForce[i] - b.force[i]).norm() > 1e-10 * std::max(b.force[i].norm(), 1e-12)
                && ++bad < 5)
            {
                ADD_FAILURE() << "after " << 100 * (chunk + 1) << " steps, fine " << i << " (d = " << 2 * p.radius[i]
                              << ") force " << p.contactForce[i].transpose() << ", brute force "
                              << b.force[i].transpose();
            }
        }
    }
    EXPECT_EQ(bad, 0u);
    EXPECT_GE(s.stats().neighbourBuilds - builds, 5) << "the list must have been rebuilt several times";
    EXPECT_LT(p.size(), std::size_t(lattice * lattice * lattice + 380)) << "fines must have been removed";
    EXPECT_GT(contacts, 100u) << "the fines must touch the packing";
}

TEST(NeighbourSearch, TwoFinesThatTurnBackTowardsEachOtherBetweenTheirLooksStayListed)
{
    // The list itself (spheres of radius 0.5, skin 0.1: the refresh distance
    // d of the candidates is 0.1): fines a and b on the x axis just beyond
    // their cut, a still sphere far away. Build 1: both look for
    // candidates. Build 2: a moves 1.1 d away from b and looks again (the
    // pair is then 2.5 d beyond its cut), b moves 0.99 d away from a and
    // keeps its candidates. Build 3: both move 0.99 d back (neither looks):
    // the pair has closed by 2.87 d since a looked, is within its cut, and
    // is tested from a's candidates: a margin of three refresh distances for
    // a moving partner keeps it, one of two would not.
    const double radius = 0.5;
    const double skin = 0.1;
    const double d = dem::NeighbourList::candidateRefresh * skin;
    const double cut = 2 * radius + skin;
    const double start = cut + 0.41 * d;
    std::vector<double> r = {radius, radius, 2.0};
    std::vector<char> frozen = {0, 0, 1};
    const std::vector<std::size_t> moving = {0, 1};
    std::vector<Vec3> x = {Vec3(0, 0, 0), Vec3(start, 0, 0), Vec3(-50, -50, -50)};
    dem::NeighbourList list;
    list.clear();
    list.build(x, r, frozen, moving, skin, 1, 1);
    EXPECT_EQ(list.size(), 0u) << "apart at the first build";
    x[0].x() = -1.1 * d;
    x[1].x() = start + 0.99 * d;
    list.build(x, r, frozen, moving, skin, 1, 1);
    EXPECT_EQ(list.size(), 0u) << "apart at the second build";
    x[0].x() = -0.11 * d;
    x[1].x() = start - 0.99 * d;
    list.build(x, r, frozen, moving, skin, 1, 1);
    ASSERT_LT(x[1].x() - x[0].x(), cut);
    ASSERT_EQ(list.size(), 1u) << "the pair within its cut at the third build";
    EXPECT_EQ(list.nbr[list.start[0]], 1);
}

TEST(NeighbourSearch, FinesOfOneSizeClassMovingEveryWayThroughAFrozenPackingMeetTheContactsOfBruteForce)
{
    // The fines of a frozen bed, of one size class (0.8 and 1 mm), in
    // clusters in the pores of a frozen lattice of 10 mm spheres, a third
    // at rest, a third at 0.3 m/s, a third at 3 m/s, each in its own
    // direction, and pairs heading at each other: they meet the packing and
    // each other from every side while
    // their pairs are found from what was near them at earlier builds (a
    // fine at rest keeps what it had, a fast one finds its partners again).
    // Over 4000 steps of 5e-7 s (a fast fine crosses 6 mm, tens of
    // rebuilds), with spatial sorts and a fifth of the fines removed half
    // way, the contacts and the contact force on every fine are those of
    // brute force every 20 steps.
    const double dt = 5e-7;
    auto sim = demTest::simulation(Vec3::Zero(), dt);
    sim.maxOverlapFraction = 0.5;
    sim.spatialSortFrom = 100;
    dem::System s(sim,
        std::vector<dem::MaterialParams>{demTest::material("m", youngModulus, poisson, density, 0, 0, 0)},
        std::vector<dem::GroupParams>{demTest::group("packing", "m", 0.01), demTest::group("fine", "m", 0.001)},
        std::vector<dem::WallParams>{});
    const int lattice = 6;
    const double spacing = 0.0099;
    demTest::addFrozenLattice(s, lattice, 0.01, spacing);
    std::mt19937_64 rng(19);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> gauss;
    const auto& p = s.particles();
    const auto fits = [&](const Vec3& x, double d)
    {
        for (std::size_t j = 0; j < p.size(); ++j)
        {
            if (0.5 * (d + 2 * p.radius[j]) - (x - p.x[j]).norm() > 0.1 * 0.5 * std::min(d, 2 * p.radius[j]))
            {
                return false;
            }
        }
        return true;
    };
    // pairs of fines on a collision course at 3 m/s each (both move: each
    // pair closes by twice what either moves between builds)
    std::size_t fines = 0;
    while (fines < 80)
    {
        const Vec3 c = Vec3(u(rng), u(rng), u(rng)) * (lattice - 1) * spacing;
        const Vec3 e = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
        const double gap = 0.001 + 0.002 * u(rng);
        if (fits(c - gap * e, 0.001) && fits(c + gap * e, 0.001))
        {
            s.addParticle(1, 0.001, c - gap * e, 3.0 * e);
            s.addParticle(1, 0.001, c + gap * e, -3.0 * e);
            fines += 2;
        }
    }
    const double speeds[3] = {0.0, 0.3, 3.0};
    while (fines < 300)
    {
        // a cluster: a fine anywhere, up to four more within a diameter of it
        const Vec3 seed = Vec3(u(rng), u(rng), u(rng)) * (lattice - 1) * spacing;
        for (int m = 0; m < 5 && fines < 300; ++m)
        {
            const double d = u(rng) < 0.5 ? 0.001 : 0.0008;
            const Vec3 x = m == 0 ? seed : Vec3(seed + 0.001 * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized());
            if (!fits(x, d))
            {
                continue;
            }
            const double speed = speeds[fines % 3];
            s.addParticle(1, d, x, speed * Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized());
            ++fines;
        }
    }
    s.step();
    const long builds = s.stats().neighbourBuilds;
    std::size_t contacts = 0;
    std::size_t fineContacts = 0;
    std::size_t bad = 0;
    for (int chunk = 0; chunk < 200; ++chunk)
    {
        if (chunk == 100)
        {
            std::vector<char> remove(p.size(), 0);
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                remove[i] = (p.group[i] != 0 && u(rng) < 0.2) ? 1 : 0;
            }
            s.removeParticles(remove);
        }
        s.step(20);
        std::vector<char> frozen(p.size());
        std::vector<char> none(p.size(), 0);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            frozen[i] = p.group[i] == 0 ? 1 : 0;
        }
        const BruteForce b = bruteForce(p, dt, &frozen);
        contacts += b.contacts;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            for (std::size_t j = i + 1; j < p.size(); ++j)
            {
                fineContacts +=
                    (!frozen[i] && !frozen[j] && (p.x[j] - p.x[i]).norm() < p.radius[i] + p.radius[j]) ? 1 : 0;
            }
        }
        EXPECT_EQ(s.stats().activeContacts, b.contacts) << "after " << 20 * (chunk + 1) << " steps";
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (!frozen[i] && (p.contactForce[i] - b.force[i]).norm() > 1e-10 * std::max(b.force[i].norm(), 1e-12)
                && ++bad < 5)
            {
                ADD_FAILURE() << "after " << 20 * (chunk + 1) << " steps, fine " << i << " force "
                              << p.contactForce[i].transpose() << ", brute force " << b.force[i].transpose();
            }
        }
    }
    EXPECT_EQ(bad, 0u);
    EXPECT_GE(s.stats().neighbourBuilds - builds, 20) << "the list must have been rebuilt many times";
    EXPECT_LT(p.size(), std::size_t(lattice * lattice * lattice + 280)) << "fines must have been removed";
    EXPECT_GT(contacts, 1000u) << "the fines must touch the packing";
    EXPECT_GT(fineContacts, 200u) << "the fines must touch each other";
}

namespace
{

/// A frozen lattice of 10 mm spheres and 120 moving ones of the same size
/// thrown at it from every side at 2 m/s (frictional: their contacts keep
/// tangential and rolling springs); sorting from sortFrom particles on.
std::unique_ptr<dem::System> thrownAtALattice(long sortFrom)
{
    auto sim = demTest::simulation(Vec3::Zero(), 1e-5);
    sim.maxOverlapFraction = 0.5;
    sim.spatialSortFrom = sortFrom;
    auto s = std::make_unique<dem::System>(sim,
        std::vector<dem::MaterialParams>{demTest::material("m", youngModulus, poisson, density, 0.3, 0.002, 0.3)},
        std::vector<dem::GroupParams>{demTest::group("packing", "m", 0.01), demTest::group("thrown", "m", 0.01)},
        std::vector<dem::WallParams>{});
    const int lattice = 5;
    const double spacing = 0.0099;
    demTest::addFrozenLattice(*s, lattice, 0.01, spacing);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> gauss;
    const auto& p = s->particles();
    const Vec3 centre = Vec3::Constant(0.5 * (lattice - 1) * spacing);
    std::size_t thrown = 0;
    while (thrown < 120)
    {
        // on a shell around the lattice, aimed near its centre, apart
        const Vec3 dir = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
        const Vec3 x = centre + (0.04 + 0.03 * std::abs(gauss(rng))) * dir;
        bool ok = true;
        for (std::size_t j = 0; j < p.size() && ok; ++j)
        {
            ok = (x - p.x[j]).norm() > 0.0105;
        }
        if (ok)
        {
            const Vec3 aim = (centre + 0.01 * Vec3(gauss(rng), gauss(rng), gauss(rng)) - x).normalized();
            s->addParticle(1, 0.01, x, 2.0 * aim);
            ++thrown;
        }
    }
    return s;
}

} // namespace

TEST(NeighbourSearch, SpheresThrownAtAFrozenLatticeOfTheirSizeKeepTheirContactHistoriesThroughSorts)
{
    // One size class for the frozen and the moving spheres: a pair of the
    // two is listed in the row of the lower index, a frozen one's. The
    // moving spheres are sorted again and again after the frozen ones,
    // which keep their places, their rows' moving partners renumbered and
    // the springs carried to the next list with them. The run follows the
    // one without sorting (its lists in insertion order) but for the order
    // of the sums: with the frozen rows' partners left unrenumbered the
    // springs go to other pairs (measured: 4e-3 m and 1.1 m/s apart after
    // 3000 steps; sorted as it is: 1.4e-17 m, 1.8e-14 m/s).
    auto sorted = thrownAtALattice(100);
    auto plain = thrownAtALattice(0);
    const auto& p = sorted->particles();
    sorted->step(1);
    plain->step(1);
    const std::size_t frozenCount = sorted->count(0);
    const std::vector<std::int64_t> frozenIds(p.id.begin(), p.id.begin() + std::ptrdiff_t(frozenCount));
    std::vector<std::int64_t> order(p.id.begin(), p.id.end());
    std::size_t reorders = 0;
    std::size_t contacts = 0;
    for (int chunk = 0; chunk < 30; ++chunk)
    {
        sorted->step(100);
        plain->step(100);
        const std::vector<std::int64_t> now(p.id.begin(), p.id.end());
        reorders += now != order ? 1 : 0;
        order = now;
        contacts += sorted->stats().activeContacts;
    }
    std::map<std::int64_t, std::size_t> at;
    for (std::size_t i = 0; i < plain->particles().size(); ++i)
    {
        at[plain->particles().id[i]] = i;
    }
    double dx = 0;
    double dv = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const std::size_t j = at.at(p.id[i]);
        dx = std::max(dx, (p.x[i] - plain->particles().x[j]).norm());
        dv = std::max(
            {dv, (p.v[i] - plain->particles().v[j]).norm(), 0.01 * (p.omega[i] - plain->particles().omega[j]).norm()});
    }
    EXPECT_TRUE(std::equal(frozenIds.begin(), frozenIds.end(), p.id.begin()))
        << "the frozen spheres should have kept their places";
    EXPECT_GE(reorders, 3u) << "the moving spheres must have been sorted several times";
    EXPECT_GT(contacts, 100u) << "the thrown spheres must touch the lattice";
    EXPECT_LE(dx, 1e-10) << "largest position difference, m";
    EXPECT_LE(dv, 1e-5) << "largest velocity difference, m/s (spin x 1 cm)";
}
