// Parameters are checked once, when the System is built: a wrong value
// throws dem::ParameterError whose keyword() names the offending field (and
// the material, group or wall it belongs to), so the solver can point at the
// dictionary entry.
#include "TestSupport.hpp"

#include "demLib/Error.hpp"
#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace
{

using demTest::Vec3;

struct Case
{
    dem::SimulationParams sim = demTest::simulation(Vec3(0, 0, -9.81), 1e-5);
    std::vector<dem::MaterialParams> materials{demTest::material("glass", 1e8, 0.3, 2500, 0.4)};
    std::vector<dem::GroupParams> groups{demTest::group("packing", "glass", 0.01)};
    std::vector<dem::WallParams> walls{demTest::plane("bottom", "glass", Vec3::Zero(), Vec3(0, 0, 1))};
    dem::ExitParams exit;

    void build() const { dem::System s(sim, materials, groups, walls, exit); }
};

/// The keyword of the ParameterError thrown by f, or "no exception".
std::string thrownKeyword(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const dem::ParameterError& e)
    {
        return e.keyword();
    }
    return "no exception";
}

bool names(const std::string& keyword, const std::string& owner, const std::string& field)
{
    return keyword.find(owner) != std::string::npos && keyword.find(field) != std::string::npos;
}

} // namespace

TEST(ParameterValidation, ValidParametersAreAcceptedAndKept)
{
    Case c;
    dem::System s(c.sim, c.materials, c.groups, c.walls, c.exit);
    // the System runs with the values it was given (none replaced by a default)
    EXPECT_EQ(s.timeStep(), 1e-5);
    EXPECT_EQ(s.simulation().gravity, Vec3(0, 0, -9.81));
    ASSERT_EQ(s.materials().size(), 1u);
    EXPECT_EQ(s.materials()[0].youngModulus, 1e8);
    EXPECT_EQ(s.materials()[0].poissonRatio, 0.3);
    EXPECT_EQ(s.materials()[0].slidingFriction, 0.4);
    ASSERT_EQ(s.groups().size(), 1u);
    EXPECT_EQ(s.groups()[0].diameter, 0.01);
    ASSERT_EQ(s.walls().size(), 1u);
    EXPECT_EQ(s.walls()[0].normal, Vec3(0, 0, 1));
    EXPECT_FALSE(s.exitParams().enabled);
    // the lower ends of the ranges that include them: no friction, no damping
    c.materials[0].slidingFriction = 0;
    c.materials[0].rollingFriction = 0;
    c.materials[0].dampingNormal = 0;
    c.materials[0].dampingTangential = 0;
    c.materials[0].rollingDamping = 0;
    EXPECT_NO_THROW(c.build());
}

TEST(ParameterValidation, NegativeStiffnessNamesYoungModulus)
{
    Case s;
    s.materials[0].youngModulus = -1e8;
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "glass", "youngModulus")) << k;
    s.materials[0].youngModulus = 0;
    const auto k0 = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k0, "glass", "youngModulus")) << k0;
}

TEST(ParameterValidation, NegativeSlidingFrictionNamesIt)
{
    Case s;
    s.materials[0].slidingFriction = -0.1;
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "glass", "slidingFriction")) << k;
}

TEST(ParameterValidation, NegativeRollingFrictionNamesIt)
{
    Case s;
    s.materials[0].rollingFriction = -1e-4;
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "glass", "rollingFriction")) << k;
}

TEST(ParameterValidation, PoissonRatioOfHalfOrMoreIsRejected)
{
    // The documented range is [0, 0.5) (Params.hpp); 0.5 is incompressible.
    Case s;
    s.materials[0].poissonRatio = 0.5;
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "glass", "poissonRatio")) << k;
}

TEST(ParameterValidation, NegativeDampingNamesIt)
{
    Case s;
    s.materials[0].dampingNormal = -0.3;
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "glass", "dampingNormal")) << k;
}

TEST(ParameterValidation, GroupWithoutMaterialNamesIt)
{
    Case s;
    s.groups[0].material = "";
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "packing", "material")) << k;
}

TEST(ParameterValidation, GroupWithUnknownMaterialNamesIt)
{
    Case s;
    s.groups[0].material = "steel";
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "packing", "material")) << k;
}

TEST(ParameterValidation, WallWithUnknownMaterialNamesIt)
{
    Case s;
    s.walls[0].material = "steel";
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "bottom", "material")) << k;
}

TEST(ParameterValidation, RectangleAxisNotPerpendicularToItsNormalIsRefused)
{
    // the solver's rule (demProperties: axis1 "a direction perpendicular to
    // normal"), not an orthogonalisation in silence
    Case s;
    dem::WallParams plate;
    plate.name = "plate";
    plate.type = dem::WallType::rectangle;
    plate.material = "glass";
    plate.normal = Vec3(0, 0, 1);
    plate.axis1 = Vec3(1, 0, 0.1);
    plate.halfLength1 = 0.1;
    plate.halfLength2 = 0.1;
    s.walls.push_back(plate);
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "plate", "axis1")) << k;
    s.walls.back().axis1 = Vec3(2, 0, 0);
    EXPECT_EQ(thrownKeyword([&] { s.build(); }), "no exception") << "any length, perpendicular";
}

TEST(ParameterValidation, SieveWithUnknownGroupNamesIt)
{
    Case s;
    s.walls[0].groups = {"fines"};
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "bottom", "groups")) << k;
}

TEST(ParameterValidation, GroupWithoutDiameterNamesIt)
{
    Case s;
    s.groups[0].diameter = 0;
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "packing", "diameter")) << k;
}

TEST(ParameterValidation, NegativeTimeStepNamesIt)
{
    Case s;
    s.sim.timeStep = -1e-6;
    const auto k = thrownKeyword([&] { s.build(); });
    EXPECT_TRUE(names(k, "simulation", "timeStep")) << k;
}

TEST(ParameterValidation, BadParticleIsRejected)
{
    Case s;
    dem::System sys(s.sim, s.materials, s.groups, s.walls);
    EXPECT_THROW(sys.addParticle(0, -0.01, Vec3(0, 0, 0.1)), dem::ParameterError);
    EXPECT_THROW(sys.addParticle(0, 0.0, Vec3(0, 0, 0.1)), dem::ParameterError);
    EXPECT_THROW(sys.addParticle(1, 0.01, Vec3(0, 0, 0.1)), dem::ParameterError);
    EXPECT_THROW(sys.addParticle(-1, 0.01, Vec3(0, 0, 0.1)), dem::ParameterError);
    EXPECT_EQ(sys.particles().size(), 0u);
}

TEST(ParameterValidation, UnknownRollingModelListsTheValidNames)
{
    try
    {
        dem::rollingModelFromName("viscous", "rollingModel");
        FAIL() << "no exception for an unknown rolling model";
    }
    catch (const dem::ParameterError& e)
    {
        EXPECT_EQ(e.keyword(), "rollingModel");
        const std::string what = e.what();
        for (const auto& n : dem::rollingModelNames())
        {
            EXPECT_NE(what.find(n), std::string::npos) << what;
        }
    }
    EXPECT_EQ(dem::rollingModelFromName("epsd", "rollingModel"), dem::RollingModel::epsd);
}

TEST(TimeStep, RayleighFractionOfTheSmallestMobileParticle)
{
    // timeStep = 0: dt = rayleighFraction * t_R of the smallest mobile sphere;
    // a smaller frozen sphere does not count. t_R(R = 0.5 mm, rho = 2500,
    // E = 1e8, nu = 0.3) = 1.368315e-5 s (the hand value of the contact-law
    // test scaled by R), so dt = 0.2 t_R = 2.73663e-6 s.
    Case s;
    s.sim.timeStep = 0;
    s.sim.rayleighFraction = 0.2;
    s.groups.push_back(demTest::group("fines", "glass", 0.001));
    s.groups.push_back(demTest::group("tiny", "glass", 0.0005));
    s.groups.back().frozen = true;
    dem::System sys(s.sim, s.materials, s.groups, s.walls);
    sys.addParticle(0, 0.01, Vec3(0, 0, 0.1));
    sys.addParticle(1, 0.001, Vec3(0.1, 0, 0.1));
    sys.addParticle(2, 0.0005, Vec3(0.2, 0, 0.1));
    EXPECT_NEAR(sys.timeStep(), 0.2 * 1.368315e-5, 1e-11);
    EXPECT_NEAR(sys.rayleighTimeMin(), 1.368315e-5, 1e-10);
}
