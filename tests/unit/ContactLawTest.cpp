// Unit tests of the pure contact-law functions of demLib/ContactLaw.hpp
// against hand values of the formulas of docs/design.md, section 2.1, and against the
// properties every contact law must have (no pull, Coulomb limit, history
// that keeps its length when the contact turns).
#include "demLib/ContactLaw.hpp"

#include <gtest/gtest.h>

#include <random>

namespace
{

using dem::Vec3;

dem::PairConstants glassPair()
{
    dem::PairConstants c;
    const double nu = 0.3;
    c.eStar = 1e8 / (2.0 * (1.0 - nu * nu));
    c.muS = 0.4;
    c.muR = 1e-4;
    c.cn = 0.3;
    c.ct = 0.3;
    c.etaR = 0.3;
    c.tangentialRatio = (2.0 - nu) / (2.0 * (1.0 - nu));
    return c;
}

dem::ContactGeometry geometry(const Vec3& n, double overlap, const Vec3& vRel)
{
    dem::ContactGeometry g;
    g.n = n.normalized();
    g.nHalf = g.n;
    g.overlap = overlap;
    g.rStar = 0.0025;
    g.mStar = 6.5e-4;
    g.vRel = vRel;
    g.omegaRel = Vec3::Zero();
    g.iStar = 0.4 * g.mStar * g.rStar * g.rStar;
    return g;
}

Vec3 randomUnit(std::mt19937_64& rng)
{
    std::normal_distribution<double> gauss;
    Vec3 v(gauss(rng), gauss(rng), gauss(rng));
    return v.normalized();
}

} // namespace

TEST(HertzContactLaw, NormalForceMatchesHandValue)
{
    // At rest (no damping force): |Fcn| = 4/3 E* sqrt(R*) delta^(3/2).
    // 4/3 * 1e7 Pa * sqrt(0.01 m * 1e-4 m) * 1e-4 m = 4/3 * 1e7 * 1e-3 * 1e-4 = 1.333... N
    // 4/3 * 2e9 * sqrt(1e-3 * 1e-5) * 1e-5 = 4/3 * 2e9 * 1e-4 * 1e-5 = 2.666... N
    struct Case
    {
        double eStar, rStar, overlap, expected;
    };
    for (const Case& k : {Case{1e7, 0.01, 1e-4, 4.0 / 3.0}, Case{2e9, 1e-3, 1e-5, 8.0 / 3.0}})
    {
        auto c = glassPair();
        c.eStar = k.eStar;
        auto g = geometry(Vec3(0, 0, 1), k.overlap, Vec3::Zero());
        g.rStar = k.rStar;
        dem::ContactHistory h;
        const auto r = dem::contactForce(g, c, h, 1e-7);
        EXPECT_NEAR(r.normalElastic, k.expected, 1e-14);
        EXPECT_NEAR(-r.force.z(), k.expected, 1e-14) << "pushes i away from j";
    }
}

TEST(HertzContactLaw, RayleighTimeMatchesHandValue)
{
    // R = 5 mm, rho = 2500, E = 1e8, nu = 0.3: G = E/(2(1+nu)) = 3.846154e7 Pa,
    // sqrt(rho/G) = 8.062258e-3 s/m, pi R sqrt(rho/G) = 1.266426e-4 s,
    // / (0.1631*0.3 + 0.8766 = 0.92553) = 1.368315e-4 s (Ning & Thornton form).
    EXPECT_NEAR(dem::rayleighTime(0.005, 2500, 1e8, 0.3), 1.368315e-4, 1e-9);
}

TEST(HertzContactLaw, NormalDampingMatchesFormula)
{
    // Approaching at vn = 0.2 m/s: Fn = Fcn + cn sqrt(6 m* E* sqrt(R* delta)) vn,
    // evaluated here from the numbers, the force pushing i away from j (-n).
    const auto c = glassPair();
    const Vec3 n(0, 0, 1);
    const double delta = 2e-5, vn = 0.2;
    auto g = geometry(n, delta, vn * n);
    dem::ContactHistory h;
    const auto r = dem::contactForce(g, c, h, 1e-7);
    const double fcn = 4.0 / 3.0 * c.eStar * std::sqrt(g.rStar * delta) * delta;
    const double fdn = c.cn * std::sqrt(6.0 * g.mStar * c.eStar * std::sqrt(g.rStar * delta)) * vn;
    EXPECT_NEAR(r.normalElastic, fcn, 1e-12 * fcn);
    EXPECT_NEAR(r.force.dot(n), -(fcn + fdn), 1e-12 * (fcn + fdn));
    EXPECT_NEAR((r.force - r.force.dot(n) * n).norm(), 0.0, 1e-15);
}

TEST(HertzContactLaw, NormalForceNeverPulls)
{
    // Separating fast: the damping term exceeds the elastic one; the total
    // normal force is clipped at zero (contacts do not pull).
    const auto c = glassPair();
    const Vec3 n(0, 1, 0);
    auto g = geometry(n, 1e-6, -10.0 * n);
    dem::ContactHistory h;
    const auto r = dem::contactForce(g, c, h, 1e-7);
    EXPECT_EQ(r.force.dot(n), 0.0);

    // and never a pull for any overlap or normal velocity (up to the round-off
    // of the tangent-plane projection, 1e-12 of the elastic force)
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 1000; ++i)
    {
        const Vec3 ni = randomUnit(rng);
        auto gi = geometry(ni, 1e-7 + 1e-4 * u(rng), (20.0 * u(rng) - 10.0) * ni);
        dem::ContactHistory hi;
        const auto ri = dem::contactForce(gi, c, hi, 1e-7);
        EXPECT_LE(ri.force.dot(ni), 1e-12 * ri.normalElastic);
    }
}

TEST(TangentialHistory, RotationIntoTangentPlaneKeepsLength)
{
    std::mt19937_64 rng(11);
    for (int i = 0; i < 1000; ++i)
    {
        const Vec3 n = randomUnit(rng);
        const Vec3 h = 1e-5 * randomUnit(rng);
        const Vec3 p = dem::rotateIntoTangentPlane(h, n);
        EXPECT_NEAR(p.norm(), h.norm(), 1e-12 * h.norm());
        EXPECT_NEAR(p.dot(n), 0.0, 1e-12 * h.norm());
        EXPECT_GE(p.dot(h), 0.0); // turned, not flipped
    }
    // the small turns of one time step (h almost in the plane): same property
    for (int i = 0; i < 1000; ++i)
    {
        const Vec3 n = randomUnit(rng);
        const Vec3 inPlane = dem::rotateIntoTangentPlane(randomUnit(rng), n).normalized() * 1e-5;
        const double tilt = std::pow(10.0, -1.0 - 6.0 * double(i) / 1000.0); // 0.1 .. 1e-7 rad
        const Vec3 h = inPlane + tilt * inPlane.norm() * n;
        const Vec3 p = dem::rotateIntoTangentPlane(h, n);
        EXPECT_NEAR(p.norm(), h.norm(), 1e-12 * h.norm()) << "tilt " << tilt;
        EXPECT_NEAR(p.dot(n), 0.0, 1e-12 * h.norm());
    }
}

TEST(TangentialHistory, DisplacementLimitedToDeltaTMax)
{
    // A large tangential velocity step: the spring stays at
    // delta_t,max = mu_s (2-nu)/(2(1-nu)) delta_n and the force is mu_s |Fcn|.
    const auto c = glassPair();
    const Vec3 n(0, 0, 1);
    const double delta = 1e-5;
    auto g = geometry(n, delta, Vec3(1.0, 0.5, 0));
    dem::ContactHistory h;
    const auto r = dem::contactForce(g, c, h, 1e-4);
    const double dtMax = c.muS * c.tangentialRatio * delta;
    EXPECT_NEAR(h.tangential.norm(), dtMax, 1e-12 * dtMax);
    EXPECT_NEAR(h.tangential.dot(n), 0.0, 1e-20);
    EXPECT_NEAR(r.tangential.norm(), c.muS * r.normalElastic, 1e-12 * r.normalElastic);
    // the force opposes the displacement
    EXPECT_LT(r.tangential.dot(Vec3(1.0, 0.5, 0)), 0.0);
}

TEST(TangentialHistory, CoulombLimitRespected)
{
    // Random geometry, history, damping and velocity: |Ft| <= mu_s |Fcn|.
    auto c = glassPair();
    c.ct = 2.0; // strong damping tries hardest to break the limit
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 2000; ++i)
    {
        const Vec3 n = randomUnit(rng);
        const double delta = 1e-7 + 1e-4 * u(rng);
        auto g = geometry(n, delta, 5.0 * randomUnit(rng));
        dem::ContactHistory h;
        h.tangential =
            dem::rotateIntoTangentPlane(c.muS * c.tangentialRatio * delta * 1.2 * u(rng) * randomUnit(rng), n);
        const auto r = dem::contactForce(g, c, h, 1e-6 * u(rng));
        EXPECT_LE(r.tangential.norm(), c.muS * r.normalElastic * (1.0 + 1e-12));
        EXPECT_LE(h.tangential.norm(), c.muS * c.tangentialRatio * delta * (1.0 + 1e-12));
    }
}

TEST(TangentialHistory, ZhuYuForceAtHalfTheSlipDisplacement)
{
    // delta_t = delta_t,max / 2, no tangential velocity, no damping:
    // |Ft| = mu_s |Fcn| (1 - (1/2)^(3/2)) = 0.6464466 mu_s |Fcn|, against delta_t.
    auto c = glassPair();
    c.ct = 0;
    const Vec3 n(1, 0, 0);
    const double delta = 3e-5;
    auto g = geometry(n, delta, Vec3::Zero());
    dem::ContactHistory h;
    const double dtMax = c.muS * c.tangentialRatio * delta;
    h.tangential = Vec3(0, 0.5 * dtMax, 0);
    const auto r = dem::contactForce(g, c, h, 1e-7);
    const double expected = c.muS * r.normalElastic * 0.6464466094067263;
    EXPECT_NEAR(r.tangential.y(), -expected, 1e-12 * expected);
    EXPECT_NEAR(r.tangential.z(), 0.0, 1e-15);
}

TEST(TangentialHistory, TangentialDampingMatchesFormula)
{
    // Sticking at delta_t = delta_t,max / 4 (after this step's increment
    // vt dt), moving at vt = 0.01 m/s along y: Ft = -(Fct delta_t_hat + Fdt),
    // Fct = mu_s |Fcn| (1 - (1 - s)^(3/2)), Fdt = ct (6 mu_s m* |Fcn| sqrt(1 - s)
    // / delta_t,max)^(1/2) vt, s = delta_t / delta_t,max (docs/design.md,
    // section 2.1), evaluated here from the numbers (0.046 N and 0.020 N:
    // their sum below the Coulomb cap mu_s |Fcn| = 0.13 N).
    const auto c = glassPair();
    const Vec3 n(0, 0, 1);
    const double delta = 2e-5, vt = 0.01, dt = 1e-7;
    auto g = geometry(n, delta, Vec3(0, vt, 0));
    const double dtMax = c.muS * c.tangentialRatio * delta;
    dem::ContactHistory h;
    h.tangential = Vec3(0, 0.25 * dtMax - vt * dt, 0);
    const auto r = dem::contactForce(g, c, h, dt);
    const double fcn = 4.0 / 3.0 * c.eStar * std::sqrt(g.rStar * delta) * delta;
    const double sr = 0.25;
    const double fct = c.muS * fcn * (1 - std::pow(1 - sr, 1.5));
    const double fdt = c.ct * std::sqrt(6 * c.muS * g.mStar * fcn * std::sqrt(1 - sr) / dtMax) * vt;
    EXPECT_NEAR(h.tangential.y(), 0.25 * dtMax, 1e-12 * dtMax);
    EXPECT_NEAR(r.tangential.y(), -(fct + fdt), 1e-12 * (fct + fdt))
        << "elastic " << fct << " N, damping " << fdt << " N";
    EXPECT_NEAR(r.tangential.x(), 0.0, 1e-15);
    // the damping part is a good fraction of the force here
    EXPECT_GT(fdt, 0.1 * fct);
}

TEST(TangentialHistory, InitialStiffnessIsMindlinNoSlip)
{
    // For delta_t << delta_t,max: Ft = 1.5 mu_s |Fcn| delta_t / delta_t,max
    // = 2 E* sqrt(R* delta_n) delta_t / ratio, i.e. kt/kn = 2(1-nu)/(2-nu) with kn =
    // dFcn/d delta = 2 E* sqrt(R* delta_n) (Mindlin 1949). Relative error of
    // the linearisation: s/4 for s = delta_t/delta_t,max = 1e-6.
    auto c = glassPair();
    c.ct = 0;
    const Vec3 n(0, 0, -1);
    const double delta = 1e-5;
    auto g = geometry(n, delta, Vec3::Zero());
    dem::ContactHistory h;
    const double dtMax = c.muS * c.tangentialRatio * delta;
    h.tangential = Vec3(1e-6 * dtMax, 0, 0);
    const auto r = dem::contactForce(g, c, h, 1e-7);
    const double kt = 2.0 * c.eStar * std::sqrt(g.rStar * delta) / c.tangentialRatio;
    EXPECT_NEAR(-r.tangential.x(), kt * 1e-6 * dtMax, 1e-6 * kt * 1e-6 * dtMax);
}

TEST(RollingResistance, ConstantTorqueOpposesRollingWithMagnitudeMuRFn)
{
    const auto c = glassPair();
    auto g = geometry(Vec3(0, 0, 1), 1e-5, Vec3::Zero());
    g.omegaRel = Vec3(3.0, -4.0, 2.0); // the twist part (z) is not resisted
    dem::ContactHistory h;
    const auto r = dem::contactForce(g, c, h, 1e-7, true);
    const double fcn = r.normalElastic;
    const Vec3 m = r.rollingTorque;
    EXPECT_NEAR(m.norm(), c.muR * fcn, 1e-15);
    EXPECT_NEAR(m.x(), -c.muR * fcn * 0.6, 1e-15);
    EXPECT_NEAR(m.y(), c.muR * fcn * 0.8, 1e-15);
    EXPECT_EQ(m.z(), 0.0);
    EXPECT_EQ(dem::contactForce(g, c, h, 1e-7, false).rollingTorque.norm(), 0.0) << "without rolling resistance";

    g.omegaRel = Vec3(0, 0, 5.0); // pure twist
    EXPECT_EQ(dem::contactForce(g, c, h, 1e-7, true).rollingTorque.norm(), 0.0);
}

TEST(RollingResistance, EpsdSpringStiffnessAndLimit)
{
    // Ai et al. (2011) model C: kr = 2.25 kn mu_r^2 with kn = |Fcn|/delta,
    // spring torque -kr * (omega dt) in one step from rest, plus the viscous
    // part -eta_r 2 sqrt(I* kr) omega; limit mu_r |Fcn| (no viscous part then).
    auto c = glassPair();
    const double delta = 1e-5, fcn = 0.5;
    auto g = geometry(Vec3(0, 0, 1), delta, Vec3::Zero());
    g.omegaRel = Vec3(0.1, 0, 0);
    const double dt = 1e-6;
    const double kr = 2.25 * (fcn / delta) * c.muR * c.muR;
    dem::ContactHistory h;
    const Vec3 m = dem::epsdRolling(g, c, fcn, h, dt);
    const double spring = -kr * dt * 0.1;
    const double viscous = -c.etaR * 2.0 * std::sqrt(g.iStar * kr) * 0.1;
    EXPECT_NEAR(h.rolling.x(), spring, 1e-12 * std::abs(spring));
    EXPECT_NEAR(m.x(), spring + viscous, 1e-12 * std::abs(spring + viscous));

    // a large rotation: the spring saturates at mu_r |Fcn|
    dem::ContactHistory h2;
    g.omegaRel = Vec3(0, 1e3, 0);
    const Vec3 m2 = dem::epsdRolling(g, c, fcn, h2, 1e-3);
    EXPECT_NEAR(m2.norm(), c.muR * fcn, 1e-12 * c.muR * fcn);
    EXPECT_LT(m2.y(), 0.0);
}

TEST(RollingResistance, EpsdDoesNotResistTwisting)
{
    // The EPSD spring and dashpot act on the rolling part of omega_i - omega_j
    // only (normal to n): a twist about the normal loads nothing, and of a
    // rolling + twisting spin only the rolling part (x, y) is resisted.
    const auto c = glassPair();
    const double fcn = 0.5;
    auto g = geometry(Vec3(0, 0, 1), 1e-5, Vec3::Zero());
    g.omegaRel = Vec3(0, 0, 5.0);
    dem::ContactHistory h;
    EXPECT_EQ(dem::epsdRolling(g, c, fcn, h, 1e-6).norm(), 0.0);
    EXPECT_EQ(h.rolling.norm(), 0.0);
    g.omegaRel = Vec3(0.1, 0, 5.0);
    dem::ContactHistory h2;
    const Vec3 m = dem::epsdRolling(g, c, fcn, h2, 1e-6);
    EXPECT_EQ(m.z(), 0.0);
    EXPECT_EQ(h2.rolling.z(), 0.0);
    EXPECT_LT(m.x(), 0.0);
}
