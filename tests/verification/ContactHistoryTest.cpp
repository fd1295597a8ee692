// The contact history (tangential spring, EPSD rolling spring) belongs to
// one contact and is cleared when the contact ends (docs/demLib.md, "Model"):
// a second impact after a separation is a first impact. A sphere skids
// obliquely onto a floor (or onto a frozen sphere), hops off it and lands
// again; the hop stays within the neighbour-list skin, so no rebuild clears
// anything that the end of the contact did not. At the top of the hop a
// fresh System is started from the sphere's state (position, velocity, spin
// copied bit for bit); both are stepped through the second impact and must
// agree bit for bit. A history kept from the first impact would add its
// stretched spring (of the order of mu_s |Fcn| at the end of a skid) to the
// second one.
#include "TestSupport.hpp"

#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace
{

using demTest::Vec3;

constexpr double diameter = 0.01;
constexpr double radius = 0.005;

class ContactHistoryCleared : public ::testing::TestWithParam<std::string>
{
};

/// Floor or frozen sphere below, the skidding sphere started at the given
/// state; the same time step for every System (given, not derived).
std::unique_ptr<dem::System> scene(
    const std::string& partner, dem::RollingModel rolling, const Vec3& x, const Vec3& v, const Vec3& omega)
{
    auto sim = demTest::simulation(Vec3(0, 0, -9.81), 2e-6, rolling);
    std::vector<dem::WallParams> walls;
    dem::GroupParams base = demTest::group("base", "glass", 0.02);
    base.frozen = true;
    if (partner == "floor")
    {
        walls.push_back(demTest::plane("floor", "glass", Vec3::Zero(), Vec3(0, 0, 1)));
    }
    auto s = std::make_unique<dem::System>(sim,
        std::vector<dem::MaterialParams>{demTest::material("glass", 1e8, 0.3, 2500, 0.5, 1e-4, 0.3)},
        std::vector<dem::GroupParams>{demTest::group("balls", "glass", diameter), base}, walls);
    if (partner == "frozenSphere")
    {
        s->addParticle(1, 0.02, Vec3(0, 0, -0.01));
    }
    s->addParticle(0, diameter, x, v, omega);
    return s;
}

} // namespace

TEST_P(ContactHistoryCleared, ASecondImpactAfterAHopIsAFirstImpact)
{
    for (dem::RollingModel rolling : {dem::RollingModel::constantTorque, dem::RollingModel::epsd})
    {
        // lands at 0.1 m/s down and 0.05 m/s across, hops about 0.1 mm
        const Vec3 x0(0, 0, radius + 2e-5);
        auto a = scene(GetParam(), rolling, x0, Vec3(0.05, 0.02, -0.1), Vec3::Zero());
        const std::size_t i = a->particles().size() - 1;
        auto inContact = [&](const dem::System& s) { return s.stats().wallContacts + s.stats().activeContacts > 0; };
        bool touched = false;
        long steps = 0;
        // through the first impact to the top of the hop
        while (steps < 200000 && !(touched && !inContact(*a) && a->particles().v[i].z() <= 0))
        {
            a->step();
            ++steps;
            touched = touched || inContact(*a);
        }
        ASSERT_TRUE(touched);
        ASSERT_LT(steps, 200000);
        const long buildsAtTop = a->stats().neighbourBuilds;
        const dem::Particles& p = a->particles();
        auto b = scene(GetParam(), rolling, p.x[i], p.v[i], p.omega[i]);
        // through the second impact and off again
        bool again = false;
        for (long k = 0; k < 200000 && !(again && !inContact(*a)); ++k)
        {
            a->step();
            b->step();
            again = again || inContact(*a);
        }
        ASSERT_TRUE(again);
        EXPECT_EQ(a->stats().neighbourBuilds, buildsAtTop) << "a rebuild in the hop";
        const dem::Particles& q = b->particles();
        const std::size_t j = q.size() - 1;
        EXPECT_EQ(p.x[i], q.x[j]) << dem::rollingModelNames()[std::size_t(rolling)];
        EXPECT_EQ(p.v[i], q.v[j]) << dem::rollingModelNames()[std::size_t(rolling)];
        EXPECT_EQ(p.omega[i], q.omega[j]) << dem::rollingModelNames()[std::size_t(rolling)];
        // the impact did something to the sliding: friction slowed it
        EXPECT_LT(p.v[i].x(), 0.05);
    }
}

INSTANTIATE_TEST_SUITE_P(Partners, ContactHistoryCleared, ::testing::Values("floor", "frozenSphere"));
