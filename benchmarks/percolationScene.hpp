// The scene of the demLib benchmarks (percolationScenes.cpp) and of
// advanceState.cpp: the paper's glass spheres, D = 10 mm packing and
// d = D/10 fines in a 15D cylinder on a sieve, fines leaving at z = 0;
// and the dense lattice of latticeScaling and decomposedLattice.
#pragma once

#include "demLib/System.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace benchScene
{

using namespace dem;

inline constexpr double D = 0.01;
inline constexpr double rho = 2500;
inline const double youngModulus = 50000 * 9.81 * M_PI * D * rho / 6; // the paper's E

inline MaterialParams glass()
{
    MaterialParams m;
    m.name = "glass";
    m.youngModulus = youngModulus;
    m.poissonRatio = 0.3;
    m.density = rho;
    m.slidingFriction = 0.3;
    m.rollingFriction = 0.001 * D;
    m.dampingNormal = 0.3;
    m.dampingTangential = 0.3;
    return m;
}

/// extraDepth: the domain that much deeper below the sieve (room for more
/// frozen spheres that no fine meets: benchmarks/packingCost.cpp).
inline std::unique_ptr<System> makeScene(
    double dt, int threads, RollingModel rolling = RollingModel::constantTorque, double extraDepth = 0)
{
    SimulationParams sim;
    sim.timeStep = dt;
    sim.threads = threads;
    sim.rollingModel = rolling;
    sim.domainMin = Vec3(-0.1, -0.1, -0.05 - extraDepth);
    sim.domainMax = Vec3(0.1, 0.1, 0.6);
    GroupParams packing;
    packing.name = "packing";
    packing.material = "glass";
    packing.diameter = D;
    GroupParams fines;
    fines.name = "fines";
    fines.material = "glass";
    fines.diameter = D / 10;
    WallParams bottom;
    bottom.name = "sieve";
    bottom.material = "glass";
    bottom.type = WallType::plane;
    bottom.normal = Vec3(0, 0, 1);
    bottom.groups = {"packing"};
    WallParams cylinder;
    cylinder.name = "cylinder";
    cylinder.material = "glass";
    cylinder.type = WallType::cylinder;
    cylinder.radius = 7.5 * D;
    ExitParams exit;
    exit.enabled = true;
    exit.groups = {"fines"};
    return std::make_unique<System>(sim, std::vector<MaterialParams>{glass()}, std::vector<GroupParams>{packing, fines},
        std::vector<WallParams>{bottom, cylinder}, exit);
}

/// A dense simple-cubic lattice of about n spheres of diameter D (spacing
/// 0.999 D: every neighbour in contact) in a box of five walls under
/// gravity, dt 1e-6 s. shuffled: stored in a random order (as a random
/// insertion leaves them) instead of row by row; spatialSortFrom as
/// SimulationParams. Not stepped.
inline std::unique_ptr<System> latticeScene(long n, int threads, bool shuffled = false, long spatialSortFrom = 1000)
{
    const long side = long(std::lround(std::cbrt(double(n))));
    const double a = 0.999 * D;
    SimulationParams sim;
    sim.timeStep = 1e-6;
    sim.threads = threads;
    sim.spatialSortFrom = spatialSortFrom;
    sim.domainMin = Vec3::Constant(-1);
    sim.domainMax = Vec3::Constant(10);
    GroupParams g;
    g.name = "spheres";
    g.material = "glass";
    g.diameter = D;
    std::vector<WallParams> walls;
    const Vec3 normals[5] = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
    const double L = double(side) * a;
    const Vec3 points[5] = {{0, 0, 0}, {0, 0, 0}, {L, 0, 0}, {0, 0, 0}, {0, L, 0}};
    for (int w = 0; w < 5; ++w)
    {
        WallParams p;
        p.name = "w" + std::to_string(w);
        p.material = "glass";
        p.normal = normals[w];
        p.point = points[w];
        walls.push_back(p);
    }
    auto s = std::make_unique<System>(sim, std::vector<MaterialParams>{glass()}, std::vector<GroupParams>{g}, walls);
    std::vector<long> order(std::size_t(side * side * side));
    std::iota(order.begin(), order.end(), 0L);
    if (shuffled)
    {
        std::mt19937_64 rng(12345);
        std::shuffle(order.begin(), order.end(), rng);
    }
    for (const long c : order)
    {
        const long i = c / (side * side);
        const long j = (c / side) % side;
        const long k = c % side;
        s->addParticle(0, D, Vec3((double(i) + 0.5) * a, (double(j) + 0.5) * a, (double(k) + 0.5) * a));
    }
    return s;
}

} // namespace benchScene
