// packingCost STATE.ckpt STEPS ROUNDS LAYERS...
//
// What the frozen packing costs a step of the frozen-bed percolation: the
// state (build/benchmarks/finesFrozenState0.ckpt, the fines released above
// the frozen bed) advanced by STEPS steps of 1e-5 s on one thread as it is,
// and with LAYERS layers of 19 x 19 frozen spheres of the packing's size
// added below the sieve (under the exit plane, where no fine comes: the
// fines' trajectories keep their physics). Runs alternated, ROUNDS rounds;
// the wall time of the steps of each run is printed. A packing that costs
// nothing beyond the fines' contacts with it gives the same time for every
// number of layers. A timed case, not part of ctest (docs/performance.md).
#include "percolationScene.hpp"

#include "demLib/Error.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

int main(int argc, char** argv)
{
    if (argc < 5)
    {
        std::fprintf(stderr, "usage: %s STATE.ckpt STEPS ROUNDS LAYERS...\n", argv[0]);
        return 2;
    }
    const long steps = std::atol(argv[2]);
    const int rounds = std::atoi(argv[3]);
    std::vector<int> layers;
    for (int a = 4; a < argc; ++a)
    {
        layers.push_back(std::atoi(argv[a]));
    }
    if (steps <= 0 || rounds <= 0)
    {
        std::fprintf(stderr, "%s: STEPS > 0 and ROUNDS > 0 expected\n", argv[0]);
        return 2;
    }
    constexpr double dt = 1e-5;
    constexpr double spacing = 1.05 * benchScene::D;
    try
    {
        for (int r = 0; r < rounds; ++r)
        {
            for (const int l : layers)
            {
                // the sieve at z = 0, the exit plane too; the lattice's top
                // at z = -0.055 m, below the scene's domain (made deeper)
                auto s = benchScene::makeScene(
                    dt, 1, dem::RollingModel::constantTorque, l == 0 ? 0.0 : 0.01 + spacing * l);
                s->readCheckpoint(argv[1]);
                s->setTimeStep(dt);
                const std::size_t before = s->particles().size();
                for (int k = 0; k < l; ++k)
                {
                    for (int a = 0; a < 19; ++a)
                    {
                        for (int b = 0; b < 19; ++b)
                        {
                            s->addParticle(0, benchScene::D,
                                dem::Vec3(-9 * spacing + spacing * a, -9 * spacing + spacing * b,
                                    -0.06 - spacing * k));
                        }
                    }
                }
                s->invalidateNeighbours();
                const std::size_t added = s->particles().size() - before;
                const auto t0 = std::chrono::steady_clock::now();
                s->step(steps);
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                std::printf("round %d: %zu particles (%zu frozen added), %ld steps: %.3f s, %.2f s per simulated s\n",
                    r + 1, before + added, added, steps, wall,
                    wall / (double(steps) * dt));
                std::fflush(stdout);
            }
        }
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
        return 1;
    }
    return 0;
}
