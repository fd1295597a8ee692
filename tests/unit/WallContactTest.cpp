// Wall contact geometry: spheres pressed into a cylinder (inside), a finite
// rectangle (face, edge, back side) and a plane feel the Hertz force of the
// overlap computed here from the geometry, along the normal from the
// nearest wall point to the centre (R_wall, m_wall infinite). One step of
// 1e-12 s from rest, no friction and no damping, so the force is a function
// of the positions only.
#include "TestSupport.hpp"

#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using demTest::Vec3;

constexpr double youngModulus = 1e8;
constexpr double poisson = 0.3;
constexpr double diameter = 0.01;
constexpr double radius = 0.005;
const double eStar = youngModulus / (2 * (1 - poisson * poisson));

dem::System systemWith(const std::vector<dem::WallParams>& walls)
{
    return dem::System(demTest::simulation(Vec3::Zero(), 1e-12),
        {demTest::material("steel", youngModulus, poisson, 7800, 0, 0, 0)},
        {demTest::group("balls", "steel", diameter)}, walls);
}

/// Expected contact force on a sphere whose nearest wall point is q.
Vec3 hertzFromPoint(const Vec3& centre, const Vec3& q)
{
    const Vec3 d = centre - q;
    const double overlap = radius - d.norm();
    if (overlap <= 0)
    {
        return Vec3::Zero();
    }
    // Hertz: 4/3 E* sqrt(R*) delta^(3/2), R* = r for a wall
    return (4.0 / 3.0) * eStar * std::sqrt(radius * overlap) * overlap * d.normalized();
}

void expectForces(dem::System& s, const std::vector<Vec3>& expected)
{
    s.step();
    const auto& p = s.particles();
    ASSERT_EQ(p.size(), expected.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double scale = std::max(expected[i].norm(), 1e-9);
        EXPECT_LE((p.contactForce[i] - expected[i]).norm(), 1e-9 * scale)
            << "sphere " << i << ": " << p.contactForce[i].transpose() << ", expected " << expected[i].transpose();
    }
}

} // namespace

TEST(WallContact, InsideOfCylinderPushesTowardsTheAxis)
{
    dem::WallParams cyl;
    cyl.name = "column";
    cyl.type = dem::WallType::cylinder;
    cyl.material = "steel";
    cyl.point = Vec3(0.01, 0.02, 0);
    cyl.axis = Vec3(0, 0, 1);
    cyl.radius = 0.05;
    cyl.axialMin = 0;
    cyl.axialMax = 0.1;
    auto s = systemWith({cyl});
    std::vector<Vec3> expected;
    for (int k = 0; k < 6; ++k)
    {
        // overlaps 0 .. 5e-5 m at six angles, heights inside the axial range
        const double phi = 1.047 * k;
        const double overlap = 1e-5 * k;
        const Vec3 radial(std::cos(phi), std::sin(phi), 0);
        const Vec3 x = cyl.point + (cyl.radius - radius + overlap) * radial + Vec3(0, 0, 0.01 + 0.015 * k);
        s.addParticle(0, diameter, x);
        expected.push_back(hertzFromPoint(x, cyl.point + cyl.radius * radial + Vec3(0, 0, x.z())));
    }
    // beyond the axial extent: no wall
    s.addParticle(0, diameter, cyl.point + Vec3(cyl.radius, 0, 0.12));
    expected.push_back(Vec3::Zero());
    // just beyond either end (by half a radius, within reach of the wall's
    // neighbour test), pressed 2e-5 m into the wall's surface: no wall there
    for (const double z : {cyl.axialMax + 0.5 * radius, cyl.axialMin - 0.5 * radius})
    {
        s.addParticle(0, diameter, cyl.point + Vec3(0, cyl.radius - radius + 2e-5, z));
        expected.push_back(Vec3::Zero());
    }
    expectForces(s, expected);
}

TEST(WallContact, RectangleFaceEdgeAndBackSide)
{
    dem::WallParams rect;
    rect.name = "plate";
    rect.type = dem::WallType::rectangle;
    rect.material = "steel";
    rect.point = Vec3(0, 0, 0);
    rect.normal = Vec3(0, 0, 1);
    rect.axis1 = Vec3(1, 0, 0);
    rect.halfLength1 = 0.04;
    rect.halfLength2 = 0.03;
    auto s = systemWith({rect});
    std::vector<Vec3> expected;
    // on the face, 4e-5 m overlap
    Vec3 x(-0.02, 0.0, radius - 4e-5);
    s.addParticle(0, diameter, x);
    expected.push_back(hertzFromPoint(x, Vec3(x.x(), x.y(), 0)));
    // on the back side (the rectangle is two-sided)
    x = Vec3(0.02, -0.01, -(radius - 3e-5));
    s.addParticle(0, diameter, x);
    expected.push_back(hertzFromPoint(x, Vec3(x.x(), x.y(), 0)));
    // beyond the edge x = +halfLength1: the nearest point is on the edge
    x = Vec3(0.04 + 0.003, 0.0, 0.0035);
    s.addParticle(0, diameter, x);
    expected.push_back(hertzFromPoint(x, Vec3(0.04, 0.0, 0)));
    // beyond the corner (+halfLength1, +halfLength2)
    x = Vec3(0.04 + 0.002, 0.03 + 0.002, 0.004);
    s.addParticle(0, diameter, x);
    expected.push_back(hertzFromPoint(x, Vec3(0.04, 0.03, 0)));
    // clear of the rectangle
    x = Vec3(0.04 + 0.004, -0.02, 0.004);
    s.addParticle(0, diameter, x);
    expected.push_back(Vec3::Zero());
    expectForces(s, expected);
}

TEST(WallContact, TiltedPlaneAndInactiveWall)
{
    const Vec3 n = Vec3(1, 2, 3).normalized();
    auto plane = demTest::plane("tilted", "steel", Vec3(0.1, 0, 0), n);
    auto later = demTest::plane("later", "steel", Vec3(0, 0, -0.3), Vec3(0, 0, 1));
    later.activeFrom = 1.0; // not there yet
    auto s = systemWith({plane, later});
    std::vector<Vec3> expected;
    const Vec3 x = plane.point + (radius - 2e-5) * n + Vec3(0.03, -0.015, 0).cross(n);
    s.addParticle(0, diameter, x);
    expected.push_back(hertzFromPoint(x, x - (x - plane.point).dot(n) * n));
    s.addParticle(0, diameter, Vec3(0.5, 0.5, -0.3 + radius - 1e-5)); // in the inactive wall
    expected.push_back(Vec3::Zero());
    expectForces(s, expected);
}
