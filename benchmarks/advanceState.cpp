// advanceState IN.ckpt OUT.ckpt STEPS DT THREADS [ROLLING]
//
// Load a state of the benchmark scene (the cached build/benchmarks/*.ckpt
// of percolationBenchmarks), advance it by STEPS steps of DT seconds in one
// call with THREADS threads (0: simulation.threads 0, one thread and the
// OpenMP maximum timed against each other, reported on stderr) and the
// rolling model ROLLING (constantTorque,
// the scene's, or epsd, none), and write the state. Two builds of demLib
// that write the same bytes follow the same trajectory bit for bit (a
// change meant to be exact is checked this way); run under
//   valgrind --tool=cachegrind --cache-sim=no advanceState ...
// it counts the instructions of the time loop, a measure of cost that does
// not depend on the load of a shared machine (docs/performance.md).
#include "percolationScene.hpp"

#include "demLib/Error.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv)
{
    if (argc != 6 && argc != 7)
    {
        std::fprintf(stderr, "usage: %s IN.ckpt OUT.ckpt STEPS DT THREADS [ROLLING]\n", argv[0]);
        return 2;
    }
    const long steps = std::atol(argv[3]);
    const double dt = std::atof(argv[4]);
    const int threads = std::atoi(argv[5]);
    if (steps < 0 || !(dt > 0) || threads < 0)
    {
        std::fprintf(stderr, "%s: STEPS >= 0, DT > 0 and THREADS >= 0 expected\n", argv[0]);
        return 2;
    }
    try
    {
        const dem::RollingModel rolling =
            argc == 7 ? dem::rollingModelFromName(argv[6], "ROLLING") : dem::RollingModel::constantTorque;
        auto s = benchScene::makeScene(dt, threads, rolling);
        s->readCheckpoint(argv[1]);
        s->setTimeStep(dt);
        s->invalidateNeighbours();
        s->step(steps);
        s->writeCheckpoint(argv[2]);
        if (const dem::ThreadTuner* t = s->threadTuner())
        {
            std::fprintf(stderr, "threads 0: %d measurements, %ld steps on 1 thread, %ld on %d; last: %.3f x one thread\n",
                t->measurements(), t->stepsOn(0), t->stepsOn(1), t->several(), t->lastSpeedUp());
        }
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
        return 1;
    }
    return 0;
}
