// Rolling resistance of one sphere on a plane wall (docs/design.md, section 2.1): the
// constant-torque model M = -mu_r |Fcn| omega_hat and the EPSD model with the
// same limit torque. Slopes by tilting gravity on a horizontal plane.
// Material: the paper's E = 50000 g pi D rho / 6 = 6.42 MPa for D = 10 mm,
// rho = 2500; mu_r = 0.05 D; mu_s = 0.3; cn = ct = 0.3.
//
// Theory (rigid sphere rolling without slip, I = 2/5 m R^2, friction force F
// at the contact, gravity g along the slope of angle theta):
//   m a = m g sin(theta) - F,  I alpha = F R - M,  a = R alpha
//   -> a (m + I/R^2) = m g sin(theta) - M/R,  a = (5/7) (g sin(theta) - M/(m R)).
// Constant torque on flat ground, M = mu_r m g: a = -(5/7) mu_r g / R,
// stopping distance v0^2 / (2|a|), stopping time v0/|a|.
// Holding on a slope needs the torque F R = m g sin(theta) R <= mu_r m g
// cos(theta): the threshold is tan(theta_c) = mu_r / R (0.1 here).
#include "TestSupport.hpp"

#include "demLib/System.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace
{

using demTest::Vec3;

constexpr double g = 9.81;
constexpr double diameter = 0.01;
constexpr double radius = 0.005;
constexpr double density = 2500;
constexpr double poisson = 0.3;
constexpr double muS = 0.3;
constexpr double muR = 0.05 * diameter;
const double youngModulus = 50000 * g * M_PI * diameter * density / 6;
const double mass = demTest::sphereMass(diameter, density);

/// Static Hertz overlap under the normal load f: f = k delta^(3/2).
double staticOverlap(double f)
{
    const double eStar = youngModulus / (2 * (1 - poisson * poisson));
    return std::pow(f / demTest::hertzStiffness(eStar, radius), 2.0 / 3.0);
}

/// One sphere resting on the plane z = 0 at its static overlap, gravity
/// tilted by theta about y (downslope is +x), velocity v0 along x with the
/// rolling spin v0/R.
std::unique_ptr<dem::System> ballOnSlope(double theta, double v0, dem::RollingModel model, double dt)
{
    auto mat = demTest::material("glass", youngModulus, poisson, density, muS, muR, 0.3);
    auto sim = demTest::simulation(Vec3(g * std::sin(theta), 0, -g * std::cos(theta)), dt, model);
    sim.domainMin = Vec3(-1, -1, -0.1);
    auto s = std::make_unique<dem::System>(sim, std::vector<dem::MaterialParams>{mat},
        std::vector<dem::GroupParams>{demTest::group("ball", "glass", diameter)},
        std::vector<dem::WallParams>{demTest::plane("floor", "glass", Vec3::Zero(), Vec3(0, 0, 1))});
    const double delta = staticOverlap(mass * g * std::cos(theta));
    s->addParticle(0, diameter, Vec3(0, 0, radius - delta), Vec3(v0, 0, 0), Vec3(0, v0 / radius, 0));
    return s;
}

/// Rolling torque on the ball (y component): total torque minus the torque
/// R n x Ft of the tangential contact force (n = -z, towards the wall).
double rollingTorque(const dem::System& s)
{
    const auto& p = s.particles();
    const Vec3 n(0, 0, -1);
    const Vec3 ft = p.contactForce[0] - p.contactForce[0].dot(n) * n;
    return (p.torque[0] - radius * n.cross(ft)).y();
}

// dt = 2e-5 s: 1/250 of the normal contact period under the ball's weight
// (2 pi sqrt(m / (1.5 m g / delta)) = 5.5 ms), 1/20 of the Rayleigh time.
constexpr double dt = 2e-5;

} // namespace

TEST(ConstantTorqueRolling, StopsAtAnalyticDistanceOnFlatGround)
{
    // v0 = 0.1 m/s: a = (5/7) mu_r g / R = 0.7007 m/s2, distance v0^2/(2a) =
    // 7.136 mm, time 0.1427 s; both within 2%. (After stopping the constant
    // torque chatters: omega flips sign every step and the ball creeps at
    // about 6e-6 m/s, a time-step artefact; see the slope test.)
    const double v0 = 0.1;
    const double a = 5.0 / 7.0 * muR * g / radius;
    auto s = ballOnSlope(0.0, v0, dem::RollingModel::constantTorque, dt);
    const auto& p = s->particles();
    double xStop = -1, tStop = -1;
    double vHalf = -1;
    const double tHalf = 0.5 * v0 / a;
    for (long n = 0; n < 20000 && tStop < 0; ++n)
    {
        s->step();
        if (vHalf < 0 && s->time() >= tHalf)
        {
            vHalf = p.v[0].x();
        }
        if (p.v[0].x() <= 0)
        {
            xStop = p.x[0].x();
            tStop = s->time();
        }
    }
    EXPECT_NEAR(xStop / (v0 * v0 / (2 * a)), 1.0, 0.02) << "stopped at " << xStop << " m";
    EXPECT_NEAR(tStop / (v0 / a), 1.0, 0.02) << "stopped at t = " << tStop << " s";
    EXPECT_NEAR(vHalf / (0.5 * v0), 1.0, 0.02) << "linear deceleration: v(t_stop/2) = " << vHalf;
}

TEST(EpsdRolling, HoldsBallOnSlopeBelowThreshold)
{
    // tan(theta) = mu_r / (2R), half the threshold. At rest the rolling
    // spring carries M = m g R sin(theta): rotation M/kr with kr = 2.25 kn mu_r^2,
    // kn = |Fcn|/delta; the tangential spring carries F = m g sin(theta):
    // delta_t from |Fct| = mu_s |Fcn| (1 - (1 - delta_t/delta_t,max)^(3/2)).
    // The centre moves by R M/kr + delta_t (2.58e-5 m) and stays there:
    // final displacement within 1%, no drift between 0.5 s and 1 s (1e-9 m).
    const double theta = std::atan(0.5 * muR / radius);
    auto s = ballOnSlope(theta, 0.0, dem::RollingModel::epsd, dt);
    const auto& p = s->particles();
    const double fcn = mass * g * std::cos(theta);
    const double delta = staticOverlap(fcn);
    const double kr = 2.25 * (fcn / delta) * muR * muR;
    const double rotation = mass * g * std::sin(theta) * radius / kr;
    const double ratio = (2 - poisson) / (2 * (1 - poisson));
    const double dtMax = muS * ratio * delta;
    const double load = std::tan(theta) / muS; // |Fct| / (mu_s |Fcn|)
    const double deltaT = dtMax * (1 - std::pow(1 - load, 2.0 / 3.0));
    const double expected = radius * rotation + deltaT;

    s->step(long(0.5 / dt));
    const double xHalf = p.x[0].x();
    s->step(long(0.5 / dt));
    EXPECT_NEAR(p.x[0].x() / expected, 1.0, 0.01) << "displacement " << p.x[0].x() << " m";
    EXPECT_NEAR(p.x[0].x() - xHalf, 0.0, 1e-9);
    EXPECT_LT(p.v[0].norm(), 1e-9);
}

TEST(EpsdRolling, RollsAboveThresholdWithLimitTorque)
{
    // tan(theta) = 2 mu_r / R, twice the threshold: the spring saturates at
    // mu_r |Fcn| and a = (5/7) g (sin(theta) - (mu_r/R) cos(theta)) =
    // 0.687 m/s2, measured between 0.2 s and 0.6 s; 1%.
    const double theta = std::atan(2 * muR / radius);
    auto s = ballOnSlope(theta, 0.0, dem::RollingModel::epsd, dt);
    const auto& p = s->particles();
    s->step(long(0.2 / dt));
    const double v1 = p.v[0].x(), t1 = s->time();
    s->step(long(0.4 / dt));
    const double a = (p.v[0].x() - v1) / (s->time() - t1);
    const double expected = 5.0 / 7.0 * g * (std::sin(theta) - muR / radius * std::cos(theta));
    EXPECT_NEAR(a / expected, 1.0, 0.01) << "a = " << a << " m/s2";
    EXPECT_NEAR(std::abs(rollingTorque(*s)) / (muR * mass * g * std::cos(theta)), 1.0, 1e-3);
}

// Constant torque on the slope of the EPSD hold test (tan(theta) = mu_r/(2R),
// half the threshold). The torque is mu_r |Fcn| at every step, its sign set
// by omega: near rest it flips every few steps (chatter). Theory of that map:
// omega rises by A = m g R sin(theta) dt / I per step and the flip adds -/+
// B = mu_r |Fcn| dt / I (B = 2A here; I = 2/5 m R^2, the flips being far
// faster than the tangential spring, 3.3 ms). The mean torque must balance
// the slope, <M> = -m g R sin(theta), while omega cycles through c, c-A,
// c-2A, c-3A (c in (2A, 3A]): <omega> in (0.5 A, 1.5 A], a steady downslope
// creep R <omega> proportional to dt, which does not hold the ball.
// Measured: creep 2.1e-5 m/s at dt = 2e-5 s, 1.4e-5 m/s at 1e-5 s (ratio
// 0.67); |M| = mu_r |Fcn| to 1e-9; <M> balances the slope to 0.5 %.
// Two tests: what the model should do (hold the ball: the mean torque
// balances the slope, and any creep vanishes with the step), and what the
// constant-torque model does (the creep of its chatter, a time-step
// artefact: that test fails, and should then be changed, if the chatter is
// removed).

namespace
{

struct SlopeRun
{
    double worstMagnitude = 0; ///< max | |M| / (mu_r |Fcn|) - 1 | after the first step
    double meanTorque = 0;     ///< <M> over the last 0.5 s / (m g R sin(theta)), sign: against the slope
    double creep = 0;          ///< mean downslope speed over the last 0.5 s, m/s
    double a = 0;              ///< A of the header, rad/s
};

SlopeRun constantTorqueOnSlope(double step)
{
    const double theta = std::atan(0.5 * muR / radius);
    const double fcn = mass * g * std::cos(theta);
    const double holding = mass * g * radius * std::sin(theta);
    const double inertia = 0.4 * mass * radius * radius;
    auto s = ballOnSlope(theta, 0.0, dem::RollingModel::constantTorque, step);
    const auto& p = s->particles();
    const long n = long(1.0 / step);
    double torqueSum = 0;
    double xHalf = 0;
    SlopeRun r;
    for (long k = 0; k < n; ++k)
    {
        s->step();
        const double m = rollingTorque(*s);
        if (k > 0) // the first step starts from omega = 0 exactly: no torque
        {
            r.worstMagnitude = std::max(r.worstMagnitude, std::abs(std::abs(m) / (muR * fcn) - 1));
        }
        if (k >= n / 2)
        {
            torqueSum += m;
        }
        if (k == n / 2)
        {
            xHalf = p.x[0].x();
        }
    }
    r.meanTorque = -torqueSum / double(n - n / 2) / holding;
    r.creep = (p.x[0].x() - xHalf) / (s->time() - 0.5);
    r.a = holding * step / inertia;
    return r;
}

} // namespace

TEST(ConstantTorqueRolling, HoldsTheSlopeBelowThresholdOnAverageAndItsCreepVanishesWithTheStep)
{
    // What the model should do below its threshold: a torque of magnitude
    // mu_r |Fcn| (1e-9) whose mean balances the slope (0.5 %), and no creep
    // in the limit dt -> 0: at half the step at most 0.8 of the creep at the
    // step (first order in dt: 0.5; measured 0.67; a ball that is held has
    // none at either), and never beyond the chatter cycle's bound 1.5 R A
    // (with 20 % for the tangential spring).
    const SlopeRun coarse = constantTorqueOnSlope(dt);
    const SlopeRun fine = constantTorqueOnSlope(0.5 * dt);
    for (const SlopeRun& r : {coarse, fine})
    {
        EXPECT_LT(r.worstMagnitude, 1e-9);
        EXPECT_NEAR(r.meanTorque, 1.0, 0.005);
        EXPECT_LT(std::abs(r.creep) / (radius * r.a), 1.6) << "creep " << r.creep << " m/s";
    }
    EXPECT_LE(std::abs(fine.creep), 0.8 * std::abs(coarse.creep) + 1e-12)
        << "creep " << coarse.creep << " m/s at dt, " << fine.creep << " m/s at dt/2";
}

TEST(ConstantTorqueRolling, ChatterMakesTheBallCreepDownASlopeBelowThreshold)
{
    // What the constant-torque model does (header): the chatter's creep, at
    // least 0.5 R A (the cycle's lower bound, with 20 % for the tangential
    // spring: 0.4 R A) at dt and dt/2. A time-step artefact of the model,
    // documented in docs/demLib.md; this test fails if it is removed.
    for (double step : {dt, 0.5 * dt})
    {
        const SlopeRun r = constantTorqueOnSlope(step);
        EXPECT_GT(r.creep / (radius * r.a), 0.4) << "dt = " << step << ": creep " << r.creep << " m/s";
        EXPECT_LT(r.creep / (radius * r.a), 1.6) << "dt = " << step << ": creep " << r.creep << " m/s";
    }
}

namespace
{

class EpsdDamping : public ::testing::TestWithParam<std::string>
{
};

} // namespace

TEST_P(EpsdDamping, RollingOscillationDecaysAtTheDampingRatioEtaR)
{
    // A ball rolling slowly on flat ground (floor, or the top of a frozen
    // sphere of radius 1 m: flat to 5e-4 at this scale) below the EPSD limit:
    // the spring kr and the dashpot 2 eta_r sqrt(I* kr) act on the rotation
    // about the contact point, of inertia I_c = I + m R^2 = 1.4 m R^2 when the
    // ball does not slip, so the rolling angle oscillates with damping ratio
    // zeta = eta_r when I* = I_c, the choice of the model (I* about the
    // contact point). Successive extrema of the spin then have the ratio
    // -exp(-pi zeta / sqrt(1 - zeta^2)) = -0.373 for eta_r = 0.3 (period 2 pi
    // sqrt(I_c / kr) / sqrt(1 - zeta^2) = 56 ms). v0 = 1 mm/s keeps the
    // spring at 17 % of its limit mu_r |Fcn|. Measured: -0.3770 on the floor,
    // -0.3769 on the sphere, over each of the first two half periods (1.2 %
    // above: the compliance of the tangential spring); tolerance 3 %.
    // With I* about the centre (0.4 m R^2) zeta would be 0.16 and the ratio 0.60.
    const bool floor = GetParam() == "floor";
    auto mat = demTest::material("glass", youngModulus, poisson, density, muS, muR, 0.3);
    auto sim = demTest::simulation(Vec3(0, 0, -g), dt, dem::RollingModel::epsd);
    sim.domainMin = Vec3(-1, -1, -2.5);
    dem::GroupParams base = demTest::group("base", "glass", 2.0);
    base.frozen = true;
    std::vector<dem::WallParams> walls;
    if (floor)
    {
        walls.push_back(demTest::plane("floor", "glass", Vec3::Zero(), Vec3(0, 0, 1)));
    }
    dem::System s(sim, {mat}, {demTest::group("ball", "glass", diameter), base}, walls);
    if (!floor)
    {
        s.addParticle(1, 2.0, Vec3(0, 0, -1));
    }
    const double v0 = 1e-3;
    const double delta = staticOverlap(mass * g); // R* differs from R by 0.5 % on the sphere
    s.addParticle(0, diameter, Vec3(0, 0, radius - delta), Vec3(v0, 0, 0), Vec3(0, v0 / radius, 0));
    const std::size_t i = s.particles().size() - 1;
    std::vector<double> extrema;
    double prev2 = 0, prev = s.particles().omega[i].y();
    for (long k = 0; k < long(0.2 / dt) && extrema.size() < 3; ++k)
    {
        s.step();
        const double w = s.particles().omega[i].y();
        if (k > 1 && (prev - prev2) * (w - prev) < 0 && std::abs(prev) > 0.05 * v0 / radius)
        {
            extrema.push_back(prev);
        }
        prev2 = prev;
        prev = w;
    }
    ASSERT_GE(extrema.size(), 3u);
    const double expected = -std::exp(-M_PI * 0.3 / std::sqrt(1 - 0.09));
    for (std::size_t k = 0; k + 1 < extrema.size(); ++k)
    {
        EXPECT_NEAR(extrema[k + 1] / extrema[k] / expected, 1.0, 0.03)
            << "extrema " << extrema[k] << ", " << extrema[k + 1] << " rad/s";
    }
}

INSTANTIATE_TEST_SUITE_P(Partners, EpsdDamping, ::testing::Values("floor", "frozenSphere"));

TEST(RollingResistance, TheRollingTorqueOfAPairIsEqualAndOppositeOnItsTwoSpheres)
{
    // Two free spheres (no gravity, no walls) hit obliquely while spinning
    // against each other. The rolling torque acts as +M on one and -M on the
    // other, so it leaves the total angular momentum L = sum (m x cross v
    // + I omega) unchanged. What does change L is the lever arm of the
    // tangential force: the torques R n x Ft use the radii, not the distance
    // d = Ri + Rj - delta, so dL/dt = delta n x Ft, at most delta_max mu_s |Fcn|
    // (here below 1e-2 of the rolling torque mu_r |Fcn|: delta_max < 3e-6 m,
    // mu_s = 0.3, mu_r = 5e-4 m). Linear momentum is conserved to round-off.
    // Measured: 0.17 % of the rolling torque's impulse mu_r int |Fcn| dt (both
    // models); tolerance 2 %, which a torque of the same sign on both would
    // change by 200 %.
    for (dem::RollingModel model : {dem::RollingModel::constantTorque, dem::RollingModel::epsd})
    {
        auto mat = demTest::material("glass", youngModulus, poisson, density, muS, muR, 0.3);
        auto sim = demTest::simulation(Vec3::Zero(), dt, model);
        dem::System s(sim, {mat}, {demTest::group("ball", "glass", diameter)}, {});
        s.addParticle(0, diameter, Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0, 30, 10));
        s.addParticle(0, diameter, Vec3(diameter + 1e-4, 0.3 * radius, 0), Vec3(-0.1, 0, 0), Vec3(5, -30, 0));
        const double inertia = 0.4 * mass * radius * radius;
        auto momentum = [&]()
        {
            const auto& p = s.particles();
            return Vec3(mass * (p.v[0] + p.v[1]));
        };
        auto angularMomentum = [&]()
        {
            const auto& p = s.particles();
            return Vec3(mass * (p.x[0].cross(p.v[0]) + p.x[1].cross(p.v[1])) + inertia * (p.omega[0] + p.omega[1]));
        };
        const Vec3 p0 = momentum();
        const Vec3 l0 = angularMomentum();
        double normalImpulse = 0;
        bool touched = false;
        for (long k = 0; k < 20000 && !(touched && s.stats().activeContacts == 0); ++k)
        {
            s.step();
            touched = touched || s.stats().activeContacts > 0;
            normalImpulse += s.particles().contactForce[0].norm() * dt; // within 5 % of int |Fcn| dt
        }
        ASSERT_TRUE(touched);
        EXPECT_LE((momentum() - p0).norm(), 1e-12 * mass * 0.1);
        const double rollingImpulse = muR * normalImpulse;
        EXPECT_LE((angularMomentum() - l0).norm(), 0.02 * rollingImpulse)
            << dem::rollingModelNames()[std::size_t(model)] << ": change " << (angularMomentum() - l0).transpose()
            << " N m s, rolling impulse " << rollingImpulse << " N m s";
    }
}
