// Drag correlations against published results derived outside the code:
// Stokes' law, the Turton-Levenspiel fit of the standard drag curve, Ergun's
// and Carman-Kozeny's packed-bed pressure drops, and the published
// correlations (Di Felice, Gidaspow's two branches, Beetstra) evaluated in
// the tests from the papers' formulas.

#include "demLib/DragLaws.hpp"
#include "demLib/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

namespace
{

const GasProperties air{1.2, 1.8e-5};

/// Turton & Levenspiel (1986) fit of the standard drag curve (Re < 2e5),
/// accurate to a few per cent of the data compiled by Clift, Grace, Weber.
double turtonLevenspielCd(double re)
{
    return 24.0 / re * (1.0 + 0.173 * std::pow(re, 0.657)) + 0.413 / (1.0 + 16300.0 * std::pow(re, -1.09));
}

double slipForRe(double re, double d)
{
    return re * air.viscosity / (air.density * d);
}

} // namespace

TEST(DragLaws, AllLawsReduceToStokesForASingleSphereInCreepingFlow)
{
    // Stokes (1851): F = 3 pi mu d U. Single sphere: eps = 1, Re = 1e-6.
    const double d = 1e-4;
    const double stokes = 3 * M_PI * air.viscosity * d;
    const double slip = slipForRe(1e-6, d);
    EXPECT_NEAR(dragCoefficient(DragLaw::singleSphere, air, d, slip, 1.0) / stokes, 1.0, 1e-4);
    EXPECT_NEAR(dragCoefficient(DragLaw::gidaspow, air, d, slip, 1.0) / stokes, 1.0, 1e-4);
    EXPECT_NEAR(dragCoefficient(DragLaw::beetstra, air, d, slip, 1.0) / stokes, 1.0, 1e-4);
    // Dallavalle's Cd = (0.63 + 4.8/sqrt(Re))^2 tends to 23.04/Re: 4% below Stokes.
    EXPECT_NEAR(dragCoefficient(DragLaw::diFelice, air, d, slip, 1.0) / stokes, 0.96, 2e-3);
}

TEST(DragLaws, SingleSphereFollowsStandardDragCurve)
{
    // Schiller-Naumann against the independent Turton-Levenspiel fit: within
    // 8% over 0.1 <= Re <= 800 (both fit the standard curve to ~5%).
    const double d = 1e-3;
    for (double re : {0.1, 1.0, 10.0, 100.0, 300.0, 800.0})
    {
        const double slip = slipForRe(re, d);
        const double beta = dragCoefficient(DragLaw::singleSphere, air, d, slip, 1.0);
        const double force = beta * slip;
        const double expected = 0.5 * air.density * slip * slip * M_PI * d * d / 4 * turtonLevenspielCd(re);
        EXPECT_NEAR(force / expected, 1.0, 0.08) << "Re = " << re;
    }
}

TEST(DragLaws, DiFeliceForceIsThePublishedCorrelation)
{
    // Di Felice (1994), Int. J. Multiphase Flow 20, 153, eqs. (6), (8), (10):
    //   F = 1/2 rho Cd(Re_s) (pi d^2/4) (eps u)^2 eps^(-chi),
    //   Cd = (0.63 + 4.8 / sqrt(Re_s))^2 (Dallavalle), Re_s = rho d eps u / mu,
    //   chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_s)^2 / 2),
    // u the interstitial slip (eps u the superficial one), evaluated here
    // from the paper, not from demLib, over the voidages of packed and
    // loosened beds and Re_s from creeping to inertial flow. The same
    // formula in other operations: agreement to round-off (1e-12). A chi
    // whose Gaussian has another width (exp(-0.3 (...)^2) instead of
    // exp(-0.5 (...)^2)) is up to 10 % off at eps = 0.4, Re_s ~ 1.
    const double d = 1e-3;
    for (double eps : {0.4, 0.5, 0.6, 0.7})
    {
        for (double reS : {0.1, 0.3, 1.0, 3.0, 10.0, 31.6, 100.0, 300.0, 1000.0})
        {
            const double u = reS * air.viscosity / (air.density * d * eps);
            const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(reS), 2) / 2.0);
            const double cd = std::pow(0.63 + 4.8 / std::sqrt(reS), 2);
            const double force =
                0.5 * air.density * cd * (M_PI * d * d / 4.0) * std::pow(eps * u, 2) * std::pow(eps, -chi);
            const double beta = dragCoefficient(DragLaw::diFelice, air, d, u, eps);
            EXPECT_NEAR(beta * u / force, 1.0, 1e-12) << "eps = " << eps << ", Re_s = " << reS;
        }
    }
}

TEST(DragLaws, DiFeliceExponentHasThePublishedValues)
{
    // chi: 3.7 far from Re = 10^1.5, 3.7 - 0.65 = 3.05 at it (Di Felice's Fig. 3)
    EXPECT_NEAR(diFeliceChi(std::pow(10.0, 1.5)), 3.05, 1e-12);
    EXPECT_NEAR(diFeliceChi(1e-6), 3.7, 1e-6);
    EXPECT_NEAR(diFeliceChi(1e8), 3.7, 1e-6);
    // one decade from the minimum: 3.7 - 0.65 exp(-1/2)
    EXPECT_NEAR(diFeliceChi(std::pow(10.0, 0.5)), 3.7 - 0.65 * 0.6065306597126334, 1e-12);
    EXPECT_NEAR(diFeliceChi(std::pow(10.0, 2.5)), 3.7 - 0.65 * 0.6065306597126334, 1e-12);
}

TEST(DragLaws, GidaspowFixedBedGivesErgunPressureDrop)
{
    // Ergun (1952): dp/L = 150 (1-eps)^2 mu U / (eps^3 d^2) + 1.75 (1-eps) rho U^2 / (eps^3 d).
    // Fixed bed, gas feels -eps grad p and the drag: eps dp/L = n beta u, n = (1-eps)/V_p.
    const double d = 0.01;
    const double eps = 0.4;
    const double vp = M_PI * d * d * d / 6;
    for (double U : {0.05, 0.5, 2.0})
    {
        const double u = U / eps;
        const double beta = dragCoefficient(DragLaw::gidaspow, air, d, u, eps);
        const double dpdz = (1 - eps) / vp * beta * u / eps;
        const double ergun = 150 * std::pow(1 - eps, 2) * air.viscosity * U / (std::pow(eps, 3) * d * d)
                             + 1.75 * (1 - eps) * air.density * U * U / (std::pow(eps, 3) * d);
        EXPECT_NEAR(dpdz / ergun, 1.0, 1e-12) << "U = " << U;
    }
}

TEST(DragLaws, GidaspowDiluteBranchIsWenYuAboveEpsPointEight)
{
    // Gidaspow (1994): eps >= 0.8, Wen & Yu: K = 3/4 Cd eps (1 - eps) rho |u - v| / d eps^-2.65,
    // Cd = 24 / Re_s (1 + 0.15 Re_s^0.687), Re_s = rho d eps |u - v| / mu (Cd = 0.44
    // above Re_s = 1000); below 0.8, Ergun: K = 150 (1 - eps)^2 mu / (eps d^2)
    // + 1.75 (1 - eps) rho |u - v| / d. beta = K V_p / (1 - eps), evaluated here
    // from the paper; the same formulas in other operations: 1e-12.
    const double d = 1e-3;
    const double vp = M_PI * d * d * d / 6;
    for (double eps : {0.5, 0.79, 0.81, 0.85, 0.95})
    {
        for (double reS : {0.1, 1.0, 10.0, 100.0, 500.0})
        {
            const double u = reS * air.viscosity / (air.density * d * eps);
            double k = 0;
            if (eps < 0.8)
            {
                k = 150 * std::pow(1 - eps, 2) * air.viscosity / (eps * d * d) + 1.75 * (1 - eps) * air.density * u / d;
            }
            else
            {
                const double cd = 24 / reS * (1 + 0.15 * std::pow(reS, 0.687));
                k = 0.75 * cd * eps * (1 - eps) * air.density * u / d * std::pow(eps, -2.65);
            }
            const double beta = dragCoefficient(DragLaw::gidaspow, air, d, u, eps);
            EXPECT_NEAR(beta / (k * vp / (1 - eps)), 1.0, 1e-12) << "eps = " << eps << ", Re_s = " << reS;
        }
    }
}

TEST(DragLaws, BeetstraIsThePublishedCorrelationAtFiniteReynoldsNumber)
{
    // Beetstra, van der Hoef, Kuipers (2007), AIChE J. 53, 489, eq. (22), phi = 1 - eps:
    //   F = 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi))
    //     + 0.413 Re / (24 eps^2) (1/eps + 3 eps phi + 8.4 Re^-0.343) / (1 + 10^(3 phi) Re^(-(1 + 4 phi)/2)),
    // F = F_d / (3 pi mu d eps |u - v|), Re = rho d eps |u - v| / mu; evaluated
    // here from the paper over eps 0.4-0.9 and Re 1-1000 (1e-12).
    const double d = 1e-3;
    for (double eps : {0.4, 0.55, 0.7, 0.9})
    {
        const double phi = 1 - eps;
        for (double re : {1.0, 10.0, 100.0, 1000.0})
        {
            const double u = re * air.viscosity / (air.density * d * eps);
            const double f = 10 * phi / (eps * eps) + eps * eps * (1 + 1.5 * std::sqrt(phi))
                             + 0.413 * re / (24 * eps * eps) * (1 / eps + 3 * eps * phi + 8.4 * std::pow(re, -0.343))
                                   / (1 + std::pow(10, 3 * phi) * std::pow(re, -(1 + 4 * phi) / 2));
            const double force = 3 * M_PI * air.viscosity * d * eps * u * f;
            const double beta = dragCoefficient(DragLaw::beetstra, air, d, u, eps);
            EXPECT_NEAR(beta * u / force, 1.0, 1e-12) << "eps = " << eps << ", Re = " << re;
        }
    }
}

TEST(DragLaws, BeetstraCreepingFlowMatchesCarmanKozeny)
{
    // Carman-Kozeny: dp/L = 180 (1-eps)^2 mu U / (eps^3 d^2) (Re -> 0).
    // Beetstra's Stokes limit is 10 phi / eps^2 + eps^2 (1 + 1.5 sqrt(phi)):
    // within 1% of Carman-Kozeny at eps = 0.4 (the second term is 0.9%).
    const double d = 0.01;
    const double eps = 0.4;
    const double vp = M_PI * d * d * d / 6;
    const double U = 1e-6;
    const double u = U / eps;
    const double beta = dragCoefficient(DragLaw::beetstra, air, d, u, eps);
    const double dpdz = (1 - eps) / vp * beta * u / eps;
    const double ck = 180 * std::pow(1 - eps, 2) * air.viscosity * U / (std::pow(eps, 3) * d * d);
    EXPECT_NEAR(dpdz / ck, 1.0, 0.01);
    EXPECT_GT(dpdz / ck, 1.0);
}

TEST(DragLaws, TerminalVelocityOfAFineOfD14IsNearFiveMetresPerSecond)
{
    // Glass 2500 kg/m3, d = 0.71 mm in air settles near 5 m/s (docs/design.md, section 2.5).
    // Solve beta(v) v = m g (1 - rho_g/rho_p) by bisection; compare with the
    // Turton-Levenspiel terminal velocity (independent Cd fit) within 5%.
    const double d = 0.01 / 14;
    const double m = 2500 * M_PI * d * d * d / 6;
    const double w = m * 9.81 * (1 - air.density / 2500);
    auto solve = [&](auto forceAt)
    {
        double lo = 0, hi = 50;
        for (int k = 0; k < 200; ++k)
        {
            const double mid = 0.5 * (lo + hi);
            (forceAt(mid) < w ? lo : hi) = mid;
        }
        return 0.5 * (lo + hi);
    };
    const double vSN = solve([&](double v) { return dragCoefficient(DragLaw::singleSphere, air, d, v, 1.0) * v; });
    const double vTL = solve(
        [&](double v)
        {
            const double re = air.density * d * v / air.viscosity;
            return 0.5 * air.density * v * v * M_PI * d * d / 4 * turtonLevenspielCd(re);
        });
    EXPECT_NEAR(vSN / vTL, 1.0, 0.05);
    EXPECT_NEAR(vSN, 5.0, 0.75);
}

TEST(DragLaws, UnknownNameListsTheValidOnes)
{
    try
    {
        dragLawFromName("Ergun", "gas.dragLaw");
        FAIL() << "no exception";
    }
    catch (const ParameterError& e)
    {
        EXPECT_EQ(e.keyword(), "gas.dragLaw");
        EXPECT_NE(std::string(e.what()).find("Gidaspow"), std::string::npos);
    }
    EXPECT_EQ(dragLawFromName("Beetstra", "k"), DragLaw::beetstra);
}
