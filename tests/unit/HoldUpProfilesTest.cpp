// dem::sampleHoldUpProfile, dem::sphereVolumeInBins (HoldUpProfile.hpp),
// dem::PlaneCrossings (PlaneFlux.hpp) and dem::residenceStatistics
// (ResidenceTime.hpp): the hold-up by bin, the bed's solid volume by bin,
// the fines crossing horizontal planes and their residence times, on
// cases worked out by hand.
#include "demLib/Error.hpp"
#include "demLib/HoldUp.hpp"
#include "demLib/HoldUpProfile.hpp"
#include "demLib/PlaneFlux.hpp"
#include "demLib/ResidenceTime.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace
{

using dem::Vec3;

void addParticle(dem::Particles& p, int group, const Vec3& x, double speed, double mass, double radius = 0.001)
{
    p.id.push_back(std::int64_t(p.id.size()));
    p.group.push_back(group);
    p.radius.push_back(radius);
    p.mass.push_back(mass);
    p.x.push_back(x);
    p.v.push_back(Vec3(speed, 0, 0));
}

double sphereVolume(double a)
{
    return 4.0 / 3.0 * M_PI * a * a * a;
}

/// Bed 0 <= z <= 0.08 in 4 slabs of 0.02 m; column radius 0.03 about the z
/// axis in 3 annuli of 0.01 m
dem::HoldUpBins columnBins()
{
    dem::HoldUpBins b;
    b.zBottom = 0;
    b.zTop = 0.08;
    b.heightBins = 4;
    b.radius = 0.03;
    b.radialBins = 3;
    return b;
}

} // namespace

TEST(HoldUpProfile, binsHoldEveryParticleOfTheBedAtRestOrMovingWithItsMass)
{
    // group 1, at rest below 0.01 m/s:
    //   mass 1 at z 0.005, r 0.005, at rest:   slab 0, annulus 0
    //   mass 2 at z 0.02 (a face), r 0.015, moving: slab 1, annulus 1
    //   mass 3 at z 0.08 (the top), r 0.025, at rest: slab 3, annulus 2
    //   mass 4 at z 0.079, r 0.012, moving:    slab 3, annulus 1
    //   above (z 0.09), below (z -0.001) and group 0: in no bin
    dem::Particles p;
    addParticle(p, 1, Vec3(0.005, 0, 0.005), 0.0, 1);
    addParticle(p, 1, Vec3(0, 0.015, 0.02), 0.5, 2);
    addParticle(p, 1, Vec3(-0.025, 0, 0.08), 0.001, 3);
    addParticle(p, 1, Vec3(0, -0.012, 0.079), 0.02, 4);
    addParticle(p, 1, Vec3(0, 0, 0.09), 0.0, 5);
    addParticle(p, 1, Vec3(0, 0, -0.001), 0.0, 6);
    addParticle(p, 0, Vec3(0, 0, 0.04), 0.0, 7);
    const dem::HoldUpBins bins = columnBins();
    const dem::HoldUpProfile prof = dem::sampleHoldUpProfile(p, 1, bins, 0.01);
    ASSERT_EQ(prof.height.size(), 4u);
    ASSERT_EQ(prof.radial.size(), 3u);
    const long heightAtRest[] = {1, 0, 0, 1}, heightMoving[] = {0, 1, 0, 1};
    const double heightMassAtRest[] = {1, 0, 0, 3}, heightMassMoving[] = {0, 2, 0, 4};
    for (std::size_t k = 0; k < 4; ++k)
    {
        EXPECT_EQ(prof.height[k].atRest, heightAtRest[k]) << "slab " << k;
        EXPECT_EQ(prof.height[k].moving, heightMoving[k]) << "slab " << k;
        EXPECT_DOUBLE_EQ(prof.height[k].massAtRest, heightMassAtRest[k]) << "slab " << k;
        EXPECT_DOUBLE_EQ(prof.height[k].massMoving, heightMassMoving[k]) << "slab " << k;
    }
    const long radialAtRest[] = {1, 0, 1}, radialMoving[] = {0, 2, 0};
    const double radialMassMoving[] = {0, 6, 0};
    for (std::size_t k = 0; k < 3; ++k)
    {
        EXPECT_EQ(prof.radial[k].atRest, radialAtRest[k]) << "annulus " << k;
        EXPECT_EQ(prof.radial[k].moving, radialMoving[k]) << "annulus " << k;
        EXPECT_DOUBLE_EQ(prof.radial[k].massMoving, radialMassMoving[k]) << "annulus " << k;
    }
    EXPECT_DOUBLE_EQ(prof.height[3].volumeAtRest, sphereVolume(0.001));
    // the profiles add up to the bed's totals of sampleHoldUp
    const dem::HoldUpSample s = dem::sampleHoldUp(p, {}, 1, bins.zBottom, bins.zTop, 0.01);
    long atRest = 0, moving = 0;
    double massAtRest = 0, massMoving = 0;
    for (const dem::HoldUpBin& b : prof.radial)
    {
        atRest += b.atRest;
        moving += b.moving;
        massAtRest += b.massAtRest;
        massMoving += b.massMoving;
    }
    EXPECT_EQ(atRest, s.staticInBed);
    EXPECT_EQ(moving, s.dynamicInBed);
    EXPECT_DOUBLE_EQ(massAtRest, s.massStatic);
    EXPECT_DOUBLE_EQ(massMoving, s.massDynamic);
    // the bins' volumes: pi R^2 H / 4 a slab; pi (r1^2 - r0^2) H an annulus
    EXPECT_DOUBLE_EQ(bins.heightBinVolume(), M_PI * 0.03 * 0.03 * 0.02);
    EXPECT_NEAR(bins.radialBinVolume(1), M_PI * (0.02 * 0.02 - 0.01 * 0.01) * 0.08, 1e-15);
    double sum = 0;
    for (int k = 0; k < 3; ++k)
    {
        sum += bins.radialBinVolume(k);
    }
    EXPECT_NEAR(sum, 4 * bins.heightBinVolume(), 1e-15);
}

TEST(HoldUpProfile, sphereVolumeInBinsIsThatOfItsCapsAndOfItsCylindricalCore)
{
    const dem::HoldUpBins bins = columnBins();
    // a sphere of radius 5 mm on the axis at z = 0.02 (a face between two
    // slabs): half in each slab, all in the first annulus
    {
        dem::Particles p;
        addParticle(p, 0, Vec3(0, 0, 0.02), 0, 1, 0.005);
        const dem::BinVolumes v = dem::sphereVolumeInBins(p, 0, bins);
        EXPECT_NEAR(v.height[0], 0.5 * sphereVolume(0.005), 1e-15);
        EXPECT_NEAR(v.height[1], 0.5 * sphereVolume(0.005), 1e-15);
        EXPECT_EQ(v.height[2], 0);
        EXPECT_NEAR(v.radial[0], sphereVolume(0.005), 1e-9 * sphereVolume(0.005));
        EXPECT_EQ(v.radial[1], 0);
    }
    // a sphere of radius a = 15 mm on the axis at z = 0.04: inside r = b =
    // 10 mm, 4/3 pi (a^3 - (a^2 - b^2)^(3/2)); the ring around it, 4/3 pi
    // (a^2 - b^2)^(3/2), in the second annulus
    {
        dem::Particles p;
        addParticle(p, 0, Vec3(0, 0, 0.04), 0, 1, 0.015);
        const dem::BinVolumes v = dem::sphereVolumeInBins(p, 0, bins);
        const double a = 0.015, b = 0.01;
        const double ring = 4.0 / 3.0 * M_PI * std::pow(a * a - b * b, 1.5);
        EXPECT_NEAR(v.radial[0], sphereVolume(a) - ring, 1e-9 * sphereVolume(a));
        EXPECT_NEAR(v.radial[1], ring, 1e-9 * sphereVolume(a));
        EXPECT_NEAR(v.radial[2], 0, 1e-15);
    }
    // a sphere of radius 5 mm at 15 mm from the axis touches both faces of
    // the second annulus from inside: all in it
    {
        dem::Particles p;
        addParticle(p, 0, Vec3(0.015, 0, 0.05), 0, 1, 0.005);
        const dem::BinVolumes v = dem::sphereVolumeInBins(p, 0, bins);
        EXPECT_NEAR(v.radial[0], 0, 1e-15);
        EXPECT_NEAR(v.radial[1], sphereVolume(0.005), 1e-9 * sphereVolume(0.005));
        EXPECT_NEAR(v.radial[2], 0, 1e-15);
    }
    // a sphere of radius a = 5 mm at z = 0.002 and 10 mm from the axis
    // (across the bed's bottom and a face of two annuli): in the bed the
    // sphere less its cap below z = 0 (h = 3 mm: pi h^2 (3a - h) / 3), the
    // same in the slabs and in the annuli
    {
        dem::Particles p;
        addParticle(p, 0, Vec3(0, 0.01, 0.002), 0, 1, 0.005);
        const dem::BinVolumes v = dem::sphereVolumeInBins(p, 0, bins);
        const double a = 0.005, h = 0.003;
        const double inBed = sphereVolume(a) - M_PI * h * h * (3 * a - h) / 3;
        EXPECT_NEAR(v.height[0], inBed, 1e-15);
        EXPECT_NEAR(v.radial[0] + v.radial[1] + v.radial[2], inBed, 1e-9 * inBed);
        EXPECT_GT(v.radial[0], 0);
        EXPECT_GT(v.radial[1], v.radial[0]); // the outer side of the face is the larger
    }
}

TEST(HoldUpProfile, withoutAColumnOnlyTheSlabsCountAndNoVolumeIsKnown)
{
    // no column (radius 0, no annuli): the slabs still class the particles;
    // their volume, and the bed's solid in them, are unknown (0)
    dem::HoldUpBins bins;
    bins.zBottom = 0;
    bins.zTop = 0.08;
    bins.heightBins = 2;
    dem::Particles p;
    addParticle(p, 1, Vec3(0.1, 0, 0.01), 0.0, 1);
    addParticle(p, 1, Vec3(-0.2, 0, 0.07), 1.0, 2);
    addParticle(p, 0, Vec3(0, 0, 0.04), 0.0, 3, 0.01);
    const dem::HoldUpProfile prof = dem::sampleHoldUpProfile(p, 1, bins, 0.01);
    ASSERT_EQ(prof.height.size(), 2u);
    EXPECT_TRUE(prof.radial.empty());
    EXPECT_EQ(prof.height[0].atRest, 1);
    EXPECT_EQ(prof.height[1].moving, 1);
    EXPECT_EQ(bins.heightBinVolume(), 0);
    const dem::BinVolumes v = dem::sphereVolumeInBins(p, 0, bins);
    EXPECT_EQ(v.height[0], 0);
    EXPECT_EQ(v.height[1], 0);
    EXPECT_TRUE(v.radial.empty());
}

TEST(PlaneFlux, crossingsOfASyntheticTrajectoryGiveTheNetDownwardMass)
{
    // planes at the bed top, mid-bed and bottom; three particles
    //   id 0, mass 1: 0.09 -> 0.05 (down 0.08) -> 0.03 (down 0.04) -> 0.045
    //     (up 0.04) -> 0.01 (down 0.04) -> exits at z -0.0001 (down 0)
    //   id 1, mass 2: 0.09 -> 0.03 (down 0.08 and 0.04 at once) -> 0.05
    //     (up 0.04) -> stays
    //   id 2, mass 4: at 0.05 at every update (any crossings between
    //     updates leave no net one)
    dem::PlaneCrossings c({0.08, 0.04, 0});
    dem::Particles p;
    addParticle(p, 1, Vec3(0, 0, 0.09), 0, 1);
    addParticle(p, 1, Vec3(0, 0, 0.09), 0, 2);
    addParticle(p, 1, Vec3(0, 0, 0.05), 0, 4);
    c.trackGroup(p, 1);
    std::vector<dem::ExitEvent> exits;
    const double z0[] = {0.05, 0.03, 0.045, 0.01};
    const double z1[] = {0.03, 0.05, 0.05, 0.05};
    for (int k = 0; k < 4; ++k)
    {
        p.x[0] = Vec3(0, 0, z0[k]);
        p.x[1] = Vec3(0, 0, z1[k]);
        c.update(p, 1, exits, 0);
    }
    // id 0 leaves: removed from the particles, its exit recorded
    exits.push_back({0, 1, 1.0, Vec3(0, 0, -0.0001), Vec3::Zero()});
    p.id.erase(p.id.begin());
    p.group.erase(p.group.begin());
    p.mass.erase(p.mass.begin());
    p.radius.erase(p.radius.begin());
    p.x.erase(p.x.begin());
    p.v.erase(p.v.begin());
    c.update(p, 1, exits, 0);
    EXPECT_EQ(c.tracked(), 2u);
    const auto& pl = c.planes();
    EXPECT_EQ(pl[0].down, 2);
    EXPECT_EQ(pl[0].up, 0);
    EXPECT_DOUBLE_EQ(pl[0].netMassDown(), 3);
    EXPECT_EQ(pl[1].down, 3);
    EXPECT_EQ(pl[1].up, 2);
    EXPECT_DOUBLE_EQ(pl[1].massDown, 1 + 2 + 1);
    EXPECT_DOUBLE_EQ(pl[1].massUp, 1 + 2);
    EXPECT_DOUBLE_EQ(pl[1].netMassDown(), 1);
    EXPECT_EQ(pl[2].down, 1);
    EXPECT_EQ(pl[2].up, 0);
    EXPECT_DOUBLE_EQ(pl[2].netMassDown(), 1);
    c.clearCounts();
    EXPECT_EQ(c.planes()[1].down, 0);
    EXPECT_EQ(c.planes()[1].height, 0.04);
}

TEST(PlaneFlux, fedMassIsInTheBedOrOutAndTheBottomFluxSumsToTheMassOut)
{
    // 200 particles fed above the bed (z 0.1) at random updates, each
    // moving by a random step between -0.009 and +0.006 m an update, leaving
    // below the exit plane z = -0.005; the planes 0.08, 0.04 and 0 (the
    // bed's bottom, above the exit). Counts cleared every 7 updates (an
    // interval) and summed.
    const std::vector<double> heights{0.08, 0.04, 0};
    dem::PlaneCrossings c(heights);
    dem::Particles p;
    std::vector<dem::ExitEvent> exits;
    std::uint64_t rng = 12345;
    const auto uniform = [&]()
    {
        rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
        return double(rng >> 11) * (1.0 / 9007199254740992.0);
    };
    std::vector<double> netSum(heights.size(), 0.0);
    double massFed = 0;
    std::vector<double> massOfId;
    std::int64_t nextId = 0;
    for (int step = 1; step <= 350; ++step)
    {
        if (nextId < 200 && uniform() < 0.6)
        {
            const double m = 1 + uniform();
            p.id.push_back(nextId);
            p.group.push_back(1);
            p.radius.push_back(0.001);
            p.mass.push_back(m);
            p.x.push_back(Vec3(0, 0, 0.1));
            p.v.push_back(Vec3::Zero());
            c.track(nextId++, 0.1, m);
            massOfId.push_back(m);
            massFed += m;
        }
        std::vector<char> gone(p.size(), 0);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            p.x[i] = p.x[i] + Vec3(0, 0, -0.009 + 0.015 * uniform());
            if (p.x[i].z() < -0.005)
            {
                exits.push_back({p.id[i], 1, double(step), p.x[i], Vec3::Zero()});
                gone[i] = 1;
            }
        }
        const std::size_t firstExit = exits.size() - std::size_t(std::count(gone.begin(), gone.end(), 1));
        dem::Particles kept;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (!gone[i])
            {
                kept.id.push_back(p.id[i]);
                kept.group.push_back(1);
                kept.radius.push_back(p.radius[i]);
                kept.mass.push_back(p.mass[i]);
                kept.x.push_back(p.x[i]);
                kept.v.push_back(p.v[i]);
            }
        }
        p = kept;
        c.update(p, 1, exits, firstExit);
        if (step % 7 == 0 || step == 350)
        {
            for (std::size_t k = 0; k < heights.size(); ++k)
            {
                netSum[k] += c.planes()[k].netMassDown();
            }
            c.clearCounts();
        }
    }
    double massOut = 0;
    for (const dem::ExitEvent& e : exits)
    {
        massOut += massOfId[std::size_t(e.id)];
    }
    double massPresent = 0;
    std::vector<double> massAbove(heights.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        massPresent += p.mass[i];
        for (std::size_t k = 0; k < heights.size(); ++k)
        {
            massAbove[k] += p.x[i].z() >= heights[k] ? p.mass[i] : 0;
        }
    }
    ASSERT_GT(exits.size(), 100u);
    ASSERT_GT(p.size(), 10u);
    // fed = in the bed (present) + out
    EXPECT_NEAR(massPresent + massOut, massFed, 1e-12 * massFed);
    // every fine fed above every plane: what crossed a plane downwards, net,
    // is the fed mass less what is above it now
    for (std::size_t k = 0; k < heights.size(); ++k)
    {
        EXPECT_NEAR(netSum[k], massFed - massAbove[k], 1e-12 * massFed) << "plane " << heights[k];
    }
    // the bottom plane: the mass out plus the mass between it and the exit
    double massBelowBottom = massPresent - massAbove[2];
    EXPECT_NEAR(netSum[2], massOut + massBelowBottom, 1e-12 * massFed);
    EXPECT_EQ(c.tracked(), p.size());
}

TEST(ResidenceTime, statisticsOfAHandMadeSet)
{
    // 3, 1, 10, 2, 4 s: mean 4; deviations -3 -2 -1 0 6, squares 50, sample
    // variance 50 / 4; quantiles (type 7, h = 4 q): 10 % h = 0.4: 1 + 0.4 x
    // 1 = 1.4; 50 %: 3; 90 % h = 3.6: 4 + 0.6 x 6 = 7.6
    const dem::ResidenceStatistics s = dem::residenceStatistics({3, 1, 10, 2, 4}, {0.1, 0.5, 0.9, 0, 1});
    EXPECT_EQ(s.count, 5);
    EXPECT_DOUBLE_EQ(s.mean, 4);
    EXPECT_DOUBLE_EQ(s.standardDeviation, std::sqrt(12.5));
    EXPECT_DOUBLE_EQ(s.min, 1);
    EXPECT_DOUBLE_EQ(s.max, 10);
    ASSERT_EQ(s.quantiles.size(), 5u);
    EXPECT_DOUBLE_EQ(s.quantiles[0], 1.4);
    EXPECT_DOUBLE_EQ(s.quantiles[1], 3);
    EXPECT_DOUBLE_EQ(s.quantiles[2], 7.6);
    EXPECT_DOUBLE_EQ(s.quantiles[3], 1);
    EXPECT_DOUBLE_EQ(s.quantiles[4], 10);
    // one value: no spread; none: nan
    const dem::ResidenceStatistics one = dem::residenceStatistics({2.5}, {0.1, 0.9});
    EXPECT_EQ(one.standardDeviation, 0);
    EXPECT_EQ(one.quantiles[0], 2.5);
    EXPECT_EQ(one.quantiles[1], 2.5);
    const dem::ResidenceStatistics none = dem::residenceStatistics({}, {0.5});
    EXPECT_EQ(none.count, 0);
    EXPECT_TRUE(std::isnan(none.mean));
    EXPECT_TRUE(std::isnan(none.quantiles[0]));
    EXPECT_THROW(dem::quantileOfSorted({1, 2}, 1.5), dem::ParameterError);
}

TEST(ResidenceTime, exitsArePairedWithTheirFeedTimesById)
{
    // ids 5, 6, 7 fed at 0.1, 0.2, 0.3 s; exits of 6 at 1.2 s, of 9 (no
    // feed time) at 1.3 s, of 5 at 1.6 s, and of 7 of another group
    const std::unordered_map<std::int64_t, double> fedAt{{5, 0.1}, {6, 0.2}, {7, 0.3}};
    const std::vector<dem::ExitEvent> exits{{6, 1, 1.2, Vec3::Zero(), Vec3::Zero()},
        {9, 1, 1.3, Vec3::Zero(), Vec3::Zero()}, {5, 1, 1.6, Vec3::Zero(), Vec3::Zero()},
        {7, 0, 1.7, Vec3::Zero(), Vec3::Zero()}};
    long unknown = -1;
    const std::vector<double> t = dem::residenceTimes(exits, 1, fedAt, unknown);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_DOUBLE_EQ(t[0], 1.0);
    EXPECT_DOUBLE_EQ(t[1], 1.5);
    EXPECT_EQ(unknown, 1);
}
