// Helpers shared by the demLib tests: parameter set-up, closed-form Hertz
// results and reference integrations of the contact ODEs that do not use
// demLib's code (only its documented model, docs/design.md, section 2.1).
#pragma once

#include "demLib/Params.hpp"
#include "demLib/System.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace demTest
{

using dem::Vec3;

inline dem::MaterialParams material(const std::string& name, double youngModulus, double poissonRatio, double density,
    double slidingFriction = 0, double rollingFriction = 0, double damping = 0)
{
    dem::MaterialParams m;
    m.name = name;
    m.youngModulus = youngModulus;
    m.poissonRatio = poissonRatio;
    m.density = density;
    m.slidingFriction = slidingFriction;
    m.rollingFriction = rollingFriction;
    m.dampingNormal = damping;
    m.dampingTangential = damping;
    m.rollingDamping = 0.3;
    return m;
}

inline dem::GroupParams group(const std::string& name, const std::string& materialName, double diameter)
{
    dem::GroupParams g;
    g.name = name;
    g.material = materialName;
    g.diameter = diameter;
    return g;
}

/// Infinite plane through point with the given normal (towards the particles).
inline dem::WallParams plane(
    const std::string& name, const std::string& materialName, const Vec3& point, const Vec3& normal)
{
    dem::WallParams w;
    w.name = name;
    w.type = dem::WallType::plane;
    w.material = materialName;
    w.point = point;
    w.normal = normal.normalized();
    return w;
}

inline dem::SimulationParams simulation(
    const Vec3& gravity, double timeStep, dem::RollingModel rolling = dem::RollingModel::none)
{
    dem::SimulationParams s;
    s.gravity = gravity;
    s.timeStep = timeStep;
    s.rollingModel = rolling;
    s.threads = 1;
    return s;
}

inline double sphereMass(double diameter, double density)
{
    return density * M_PI * diameter * diameter * diameter / 6.0;
}

/// 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2 (Hertz; one material: E/(2(1-nu^2))).
inline double effectiveModulus(double e1, double nu1, double e2, double nu2)
{
    return 1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2);
}

/// Hertz stiffness k in F = k delta^(3/2): k = 4/3 E* sqrt(R*).
inline double hertzStiffness(double eStar, double rStar)
{
    return 4.0 / 3.0 * eStar * std::sqrt(rStar);
}

/// Peak overlap of an undamped Hertz impact, from the energy balance
/// 1/2 m* v0^2 = 2/5 k delta_max^(5/2).
inline double hertzMaxOverlap(double mStar, double rStar, double eStar, double v0)
{
    const double k = hertzStiffness(eStar, rStar);
    return std::pow(5.0 * mStar * v0 * v0 / (4.0 * k), 0.4);
}

/// Duration of an undamped Hertz impact: t_c = 2 (delta_max/v0) int_0^1 ds/sqrt(1-s^(5/2)),
/// the integral being (2/5) B(2/5, 1/2) = 1.4716 (so t_c = 2.943 delta_max/v0
/// = 3.218 (m*/k)^(2/5) v0^(-1/5) = 2.868 (m*^2/(R* E*^2 v0))^(1/5)).
inline double hertzContactTime(double mStar, double rStar, double eStar, double v0)
{
    const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
    return 2.0 * integral * hertzMaxOverlap(mStar, rStar, eStar, v0) / v0;
}

/// Result of a reference integration of one normal impact.
struct NormalImpactReference
{
    double contactTime = 0;    ///< s
    double maxOverlap = 0;     ///< m
    double restitution = 0;    ///< separation speed / approach speed
    double elasticImpulse = 0; ///< int |Fcn| dt, N s
};

/// RK4 integration of m* x'' = -max(0, k x^(3/2) + cn sqrt(6 m* E* sqrt(R* x)) x')
/// from x = 0, x' = v0 until x returns to 0 (docs/design.md, section 2.1: Hertz with the
/// Tsuji-type damping, the total normal force clipped at zero). The step is
/// 1/steps of the undamped Hertz contact time.
inline NormalImpactReference normalImpactReference(
    double mStar, double rStar, double eStar, double cn, double v0, long steps = 40000)
{
    const double k = hertzStiffness(eStar, rStar);
    const double h = hertzContactTime(mStar, rStar, eStar, v0) / double(steps);
    // state: overlap x, closing speed v, elastic impulse j
    using State = std::array<double, 3>;
    auto rate = [&](const State& s) -> State
    {
        const double x = std::max(s[0], 0.0);
        const double fe = k * x * std::sqrt(x);
        const double fd = cn * std::sqrt(6.0 * mStar * eStar * std::sqrt(rStar * x)) * s[1];
        const double f = std::max(fe + fd, 0.0);
        return {s[1], -f / mStar, fe};
    };
    State s{0.0, v0, 0.0};
    NormalImpactReference r;
    double t = 0;
    for (long n = 0; n < 100 * steps; ++n)
    {
        const State k1 = rate(s);
        State tmp;
        for (int i = 0; i < 3; ++i)
            tmp[i] = s[i] + 0.5 * h * k1[i];
        const State k2 = rate(tmp);
        for (int i = 0; i < 3; ++i)
            tmp[i] = s[i] + 0.5 * h * k2[i];
        const State k3 = rate(tmp);
        for (int i = 0; i < 3; ++i)
            tmp[i] = s[i] + h * k3[i];
        const State k4 = rate(tmp);
        State next;
        for (int i = 0; i < 3; ++i)
        {
            next[i] = s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        r.maxOverlap = std::max(r.maxOverlap, next[0]);
        if (next[0] <= 0.0 && n > 0)
        {
            // linear interpolation of the crossing within the last step
            const double f = s[0] / (s[0] - next[0]);
            r.contactTime = t + f * h;
            r.restitution = -(s[1] + f * (next[1] - s[1])) / v0;
            r.elasticImpulse = s[2] + f * (next[2] - s[2]);
            return r;
        }
        s = next;
        t += h;
    }
    return r; // never separated: contactTime stays 0, which fails any test using it
}

/// Normal damping coefficient cn that gives the restitution coefficient e in
/// the reference integration (bisection; e falls monotonically with cn).
inline double dampingForRestitution(double e, double mStar, double rStar, double eStar)
{
    double lo = 0.0, hi = 2.0;
    for (int it = 0; it < 60; ++it)
    {
        const double mid = 0.5 * (lo + hi);
        const double em = normalImpactReference(mStar, rStar, eStar, mid, 1.0, 20000).restitution;
        (em > e ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// Tangential restitution of the contact point of a sphere hitting a wall
/// in the sticking limit (tangential velocity -> 0 against mu_s v_n): the
/// tangential spring never reaches its Coulomb limit and only its initial
/// stiffness matters. The Zhu-Yu law (docs/design.md, section 2.1) linearised at small
/// delta_t is Ft = -kt(delta_n) delta_t with kt = 1.5 k sqrt(delta_n) / ratio,
/// ratio = (2-nu)/(2(1-nu)): Mindlin's no-slip stiffness 8 G* a. The contact
/// point of a solid sphere (I = 2/5 m R^2) accelerates as w' = 3.5 Ft / m.
/// totalForm: Ft = -kt(delta_n) u (the Zhu-Yu law: the force is a function of
/// the accumulated displacement, docs/design.md section 2.1); otherwise incremental
/// dFt = -kt dU (Mindlin-Deresiewicz, as in Maw, Barber & Fawcett 1976).
/// Returns w_out / w_in; elastic normal impact (no damping).
inline double stickingTangentialRestitution(double poissonRatio, bool totalForm, long steps = 40000)
{
    // units: m = R = E* = 1 (the result depends on nu only), v0 = 1
    const double mass = 1, rStar = 1, eStar = 1, v0 = 1;
    const double k = hertzStiffness(eStar, rStar);
    const double ratio = (2.0 - poissonRatio) / (2.0 * (1.0 - poissonRatio));
    const double h = hertzContactTime(mass, rStar, eStar, v0) / double(steps);
    // state: overlap x, closing speed v, tangential displacement u,
    // contact point velocity w, tangential force ft (incremental form)
    using State = std::array<double, 5>;
    auto rate = [&](const State& s) -> State
    {
        const double x = std::max(s[0], 0.0);
        const double kt = 1.5 * k * std::sqrt(x) / ratio;
        const double ft = totalForm ? -kt * s[2] : s[4];
        return {s[1], -k * x * std::sqrt(x) / mass, s[3], 3.5 * ft / mass, -kt * s[3]};
    };
    const double w0 = 1.0;
    State s{0.0, v0, 0.0, w0, 0.0};
    for (long n = 0; n < 100 * steps; ++n)
    {
        State k1 = rate(s), tmp, k2, k3, k4, next;
        for (int i = 0; i < 5; ++i)
            tmp[i] = s[i] + 0.5 * h * k1[i];
        k2 = rate(tmp);
        for (int i = 0; i < 5; ++i)
            tmp[i] = s[i] + 0.5 * h * k2[i];
        k3 = rate(tmp);
        for (int i = 0; i < 5; ++i)
            tmp[i] = s[i] + h * k3[i];
        k4 = rate(tmp);
        for (int i = 0; i < 5; ++i)
        {
            next[i] = s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if (next[0] <= 0.0 && n > 0)
        {
            const double f = s[0] / (s[0] - next[0]);
            return (s[3] + f * (next[3] - s[3])) / w0;
        }
        s = next;
    }
    return 0;
}

/// Hertz elastic energy stored in a contact of overlap delta: 2/5 k delta^(5/2).
inline double hertzEnergy(double eStar, double rStar, double overlap)
{
    return overlap > 0 ? 0.4 * hertzStiffness(eStar, rStar) * std::pow(overlap, 2.5) : 0.0;
}

/// A simple cubic lattice of side^3 spheres of one diameter in group 0,
/// centres spacing apart from the origin (below the diameter: neighbours
/// overlap), frozen: the packing of the neighbour-search tests.
inline void addFrozenLattice(dem::System& s, int side, double diameter, double spacing)
{
    for (int a = 0; a < side; ++a)
    {
        for (int b = 0; b < side; ++b)
        {
            for (int c = 0; c < side; ++c)
            {
                s.addParticle(0, diameter, Vec3(a, b, c) * spacing);
            }
        }
    }
    s.setGroupFrozen(0, true);
}

/// A column of radius 4 cm of soft frictional glass (E = 1e7 Pa, mu_s 0.4,
/// mu_r 0.5 mm, cn = ct = 0.3): packing 8-12 mm held by a sieve at z = 0,
/// fines of 2 mm that leave through an exit plane at z = -0.02 m; no
/// particles yet.
/// The glass column of radius 4 cm with a sieve at z = 0 that holds the
/// group "packing" and an exit plane at z = -2 cm for exitGroups, for the
/// groups given (the first one "packing").
inline std::unique_ptr<dem::System> sievedColumnOf(const dem::SimulationParams& sim,
    const std::vector<dem::GroupParams>& groups, const std::vector<std::string>& exitGroups)
{
    dem::WallParams column;
    column.name = "column";
    column.type = dem::WallType::cylinder;
    column.material = "glass";
    column.radius = 0.04;
    auto sieve = plane("sieve", "glass", Vec3::Zero(), Vec3(0, 0, 1));
    sieve.groups = {"packing"};
    dem::ExitParams exit;
    exit.enabled = true;
    exit.point = Vec3(0, 0, -0.02);
    exit.groups = exitGroups;
    return std::make_unique<dem::System>(sim,
        std::vector<dem::MaterialParams>{material("glass", 1e7, 0.3, 2500, 0.4, 5e-4, 0.3)}, groups,
        std::vector<dem::WallParams>{sieve, column}, exit);
}

/// The packing spheres of the sieved column: 8 to 12 mm.
inline dem::GroupParams sievedColumnPacking()
{
    dem::GroupParams packing = group("packing", "glass", 0);
    packing.diameterMin = 0.008;
    packing.diameterMax = 0.012;
    return packing;
}

/// 200 spheres of "packing" placed at random without overlap above the
/// sieve of sievedColumnOf (0 < z < 0.1 m, the column's radius), at rest;
/// returns their insertion parameters for the caller's next insertions.
inline dem::InsertionParams insertSievedColumnPacking(dem::System& s, std::uint64_t seed)
{
    dem::InsertionParams ins;
    ins.group = "packing";
    ins.count = 200;
    ins.seed = seed;
    ins.region.radius = 0.04;
    ins.region.centre = Vec3(0, 0, 0.05);
    ins.region.height = 0.1;
    s.insertRandom(ins);
    return ins;
}

inline std::unique_ptr<dem::System> sievedColumn(const dem::SimulationParams& sim)
{
    return sievedColumnOf(sim, {sievedColumnPacking(), group("fines", "glass", 0.002)}, {"fines"});
}

/// The chaotic pour of sievedColumn: 300 packing spheres falling at
/// 0.5 m/s, 150 fines thrown into them at 2 m/s from z = 0.2 m, and 50
/// fines below the sieve that leave through the exit plane.
inline std::unique_ptr<dem::System> sievedColumnPour(const dem::SimulationParams& sim)
{
    auto s = sievedColumn(sim);
    dem::InsertionParams ins;
    ins.group = "packing";
    ins.count = 300;
    ins.seed = 21;
    ins.region.radius = 0.04;
    ins.region.height = 0.2;
    ins.velocity = Vec3(0, 0, -0.5);
    s->insertRandom(ins);
    ins.group = "fines";
    ins.count = 150;
    ins.seed = 22;
    ins.region.centre = Vec3(0, 0, 0.2);
    ins.region.height = 0.01;
    ins.velocity = Vec3(0, 0, -2.0);
    s->insertRandom(ins);
    ins.count = 50;
    ins.seed = 23;
    ins.region.centre = Vec3(0, 0, -0.019);
    ins.region.height = 0.018;
    ins.velocity = Vec3::Zero();
    s->insertRandom(ins);
    return s;
}

} // namespace demTest
