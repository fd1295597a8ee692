// A frozen group (System::setGroupFrozen: the settled packing of the
// percolation) is an immovable body that still collides: a mobile sphere
// meets it as it would meet a sphere of infinite mass. Against outside
// values:
// - a sphere of radius R dropped at v0 on a frozen sphere of the same
//   radius, no gravity: the contact is that of a mass m (the mobile
//   sphere's; 1/m* = 1/m + 0) with R* = R/2 and the pair's E*: contact time
//   and peak overlap of Hertz theory (undamped: t_c = 2.943 delta_max / v0,
//   delta_max = (5 m v0^2 / (4 k))^(2/5), k = 4/3 E* sqrt(R*)) and, damped,
//   the restitution of the RK4 integration of the contact ODE with that m*
//   (TestSupport's normalImpactReference), at a step of 2e-6 s, about 300
//   steps per contact. Measured: t_c / theory 0.999995, delta_max / theory
//   1.000003, undamped e 1.000001, damped e / reference 0.99988 (0.466992
//   against 0.467046); tolerances 1e-3, eight times the largest of these
//   (a partner of finite mass, m* = m/2, would be off by 24 % in t_c). The
//   frozen sphere's position is unchanged to the last bit and its velocity
//   and spin stay zero;
// - a sphere resting on a frozen sphere under gravity: the static Hertz
//   overlap of its weight, m g = k delta^(3/2) (1e-4 relative: the damped
//   oscillation has died out after 1 s, 700 contact periods); the frozen
//   sphere's contact force, summed for output by refreshFrozenContactForces,
//   is the weight it carries, -m g (1e-4);
// - the frozen sphere's own mass does not enter: a frozen sphere 1000 times
//   denser gives the same trajectory bit for bit.
#include "TestSupport.hpp"

#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace
{

using demTest::Vec3;

constexpr double youngModulus = 1e8;
constexpr double poisson = 0.3;
constexpr double density = 2500;
constexpr double diameter = 0.01;
constexpr double radius = 0.005;

/// Two groups, "bed" (frozen once a particle is in it) and "balls", of the
/// materials bedMaterial and glass; the frozen sphere at the origin.
std::unique_ptr<dem::System> twoSpheres(const Vec3& gravity, double damping, double bedDensity = density)
{
    // a given step, 2e-6 s: about 300 steps per contact at 0.5 m/s (the
    // default 0.2 of the Rayleigh time, 2.7e-5 s, gives 22, and the O(dt)
    // bias of the damped restitution reaches 2 % there)
    auto sim = demTest::simulation(gravity, 2e-6, dem::RollingModel::none);
    sim.domainMin = Vec3::Constant(-1);
    sim.domainMax = Vec3::Constant(1);
    std::vector<dem::MaterialParams> materials{
        demTest::material("glass", youngModulus, poisson, density, 0.5, 0, damping)};
    std::string bedMaterial = "glass";
    if (bedDensity != density)
    {
        materials.push_back(demTest::material("dense", youngModulus, poisson, bedDensity, 0.5, 0, damping));
        bedMaterial = "dense";
    }
    auto s = std::make_unique<dem::System>(sim, materials,
        std::vector<dem::GroupParams>{
            demTest::group("bed", bedMaterial, diameter), demTest::group("balls", "glass", diameter)},
        std::vector<dem::WallParams>{});
    s->addParticle(0, diameter, Vec3(0, 0, 0));
    s->setGroupFrozen(0, true);
    return s;
}

double eStar()
{
    return demTest::effectiveModulus(youngModulus, poisson, youngModulus, poisson);
}

struct Impact
{
    double contactTime = 0;
    double maxOverlap = 0;
    double restitution = 0;
};

/// The mobile sphere (index 1) approaching the frozen one along -z at v0,
/// stepped until it separates.
Impact dropOnFrozen(dem::System& s, double v0)
{
    const double gap = 1e-5;
    s.addParticle(1, diameter, Vec3(0, 0, diameter + gap), Vec3(0, 0, -v0));
    Impact r;
    bool inContact = false;
    double tIn = 0;
    for (long n = 0; n < 2000000; ++n)
    {
        s.step(1);
        const auto& p = s.particles();
        const std::size_t i = p.id[0] == 1 ? 0 : 1;
        const std::size_t j = 1 - i;
        const double overlap = diameter - (p.x[i] - p.x[j]).norm();
        if (!inContact && overlap > 0)
        {
            inContact = true;
            // the crossing, interpolated within the step (approach at v0)
            tIn = s.time() - overlap / v0;
        }
        if (inContact)
        {
            r.maxOverlap = std::max(r.maxOverlap, overlap);
            if (overlap <= 0)
            {
                const double vOut = p.v[i].z();
                r.restitution = vOut / v0;
                r.contactTime = s.time() + overlap / vOut - tIn;
                return r;
            }
        }
    }
    return r;
}

} // namespace

TEST(FrozenGroup, SphereDroppedOnAFrozenSphereMeetsItAsAnImmovableSphere)
{
    const double v0 = 0.5;
    const double m = demTest::sphereMass(diameter, density);
    const double rStar = 0.5 * radius;
    // undamped: Hertz theory with m* = m
    {
        auto s = twoSpheres(Vec3::Zero(), 0.0);
        const Vec3 frozenAt = s->particles().x[0];
        const Impact r = dropOnFrozen(*s, v0);
        const double dMax = demTest::hertzMaxOverlap(m, rStar, eStar(), v0);
        const double tc = demTest::hertzContactTime(m, rStar, eStar(), v0);
        EXPECT_NEAR(r.contactTime / tc, 1.0, 1e-3) << "t_c " << r.contactTime << " s, theory " << tc;
        EXPECT_NEAR(r.maxOverlap / dMax, 1.0, 1e-3) << "delta_max " << r.maxOverlap << " m, theory " << dMax;
        EXPECT_NEAR(r.restitution, 1.0, 1e-3);
        const auto& p = s->particles();
        const std::size_t f = p.id[0] == 0 ? 0 : 1;
        EXPECT_EQ(p.x[f], frozenAt);
        EXPECT_EQ(p.v[f].norm(), 0.0);
        EXPECT_EQ(p.omega[f].norm(), 0.0);
        // with m* = m/2, as an equal mobile partner would give, t_c would be
        // 2^(-2/5) = 0.76 times as long: the test tells the two apart
        EXPECT_GT(r.contactTime / demTest::hertzContactTime(0.5 * m, rStar, eStar(), v0), 1.2);
    }
    // damped (cn = 0.3): the restitution of the contact ODE with m* = m
    {
        auto s = twoSpheres(Vec3::Zero(), 0.3);
        const Impact r = dropOnFrozen(*s, v0);
        const double eRef = demTest::normalImpactReference(m, rStar, eStar(), 0.3, v0).restitution;
        EXPECT_NEAR(r.restitution / eRef, 1.0, 1e-3) << "e = " << r.restitution << ", reference " << eRef;
    }
}

TEST(FrozenGroup, SphereRestingOnAFrozenSphereHasTheHertzOverlapOfItsWeightWhichTheFrozenOneCarries)
{
    const double g = 9.81;
    const double m = demTest::sphereMass(diameter, density);
    const double k = demTest::hertzStiffness(eStar(), 0.5 * radius);
    const double delta = std::pow(m * g / k, 2.0 / 3.0);
    auto s = twoSpheres(Vec3(0, 0, -g), 0.3);
    // released 1 % of the static overlap above its rest position, on the axis
    s->addParticle(1, diameter, Vec3(0, 0, diameter - 0.99 * delta));
    s->step(std::lround(1.0 / s->timeStep()));
    s->refreshFrozenContactForces();
    const auto& p = s->particles();
    const std::size_t f = p.id[0] == 0 ? 0 : 1;
    const std::size_t b = 1 - f;
    const double overlap = diameter - (p.x[b] - p.x[f]).norm();
    EXPECT_NEAR(overlap / delta, 1.0, 1e-4) << "overlap " << overlap << " m, Hertz " << delta;
    EXPECT_NEAR(p.contactForce[f].z() / (-m * g), 1.0, 1e-4)
        << "force on the frozen sphere " << p.contactForce[f].transpose() << " N, weight " << m * g << " N";
    EXPECT_NEAR(p.contactForce[f].x(), 0.0, 1e-12);
    EXPECT_NEAR(p.contactForce[f].y(), 0.0, 1e-12);
}

TEST(FrozenGroup, TheFrozenSpheresOwnMassDoesNotEnter)
{
    const double v0 = 0.5;
    auto a = twoSpheres(Vec3(0, 0, -9.81), 0.3);
    auto b = twoSpheres(Vec3(0, 0, -9.81), 0.3, 1000 * density);
    const Impact ra = dropOnFrozen(*a, v0);
    const Impact rb = dropOnFrozen(*b, v0);
    // the same time step for both (the Rayleigh time of the mobile sphere)
    ASSERT_EQ(a->timeStep(), b->timeStep());
    EXPECT_EQ(ra.restitution, rb.restitution);
    EXPECT_EQ(ra.contactTime, rb.contactTime);
    a->step(2000);
    b->step(2000);
    const auto& pa = a->particles();
    const auto& pb = b->particles();
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i)
    {
        EXPECT_EQ(pa.x[i], pb.x[i]) << "particle " << pa.id[i];
        EXPECT_EQ(pa.v[i], pb.v[i]) << "particle " << pa.id[i];
    }
}
