// Google Benchmark of demLib on the percolation scenes. All at
// one time step per scene, as LIGGGHTS was measured (docs/performance.md).
//   (a) settling: 3000 spheres D = 10 mm poured into a 15D cylinder and
//       settling to rest, dt = 1e-6 s. The settling is sampled by states
//       taken every 0.05 s of a settling computed once (at dt 2e-5 s, cached),
//       from the poured state (t = 0) to rest (t = 0.4 s, kinetic energy
//       below 1e-7 J per particle); each state is advanced at dt 1e-6 s
//       by the same number of steps, so the rate is the time average over
//       the settling. denseBed is its last state alone (the bed at rest).
//   (b) finesFrozenBed: 500 fines d = D/10 released above that bed, frozen,
//       percolating through it at dt = 1e-5 s: the first 0.4 s from the
//       release (fall, entry, descent through the upper bed; no fine has
//       left yet) are run in each iteration; also reported as wall seconds
//       per simulated second.
//   (c) finesMobileBed: the same with the bed mobile (3500 mobile), dt = 1e-6 s,
//       sampled as (a) by states every 0.05 s of a percolation computed once
//       (at dt 1e-5 s, cached) over the same first 0.4 s.
//   (d) latticeScaling: a dense lattice of 1e3 to 1e6 spheres, stored in
//       lattice order or (shuffled:1, 1e5 and 1e6) in a random order, with
//       demLib's spatial sorting (sort:1) or without (sort:0).
// items_per_second is particle-steps per second (mobile and frozen particles
// of the scene counted, as LIGGGHTS counts atoms). Counters: pairs per
// particle in the neighbour list, contacts per particle, neighbour-list
// builds per 1000 steps, bytes per particle, and heap allocations per step
// in the timed loop (operator new is counted in this executable).
//
//   build/benchmarks/percolationBenchmarks [--benchmark_filter=...]
// The states are built once (about a minute) and cached as *.ckpt in the
// working folder.

#include "percolationScene.hpp"

#include "demLib/Preparation.hpp"
#include "demLib/System.hpp"

#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <numeric>
#include <random>

using namespace dem;
using namespace benchScene;

namespace
{

/// Heap allocations (operator new) of this process, counted to show that
/// the time loop does not allocate.
std::atomic<long> allocations{0};

/// Stage states of a process computed once at a coarse step: cache files
/// prefix<k>.ckpt, k = 0 .. count-1, written by make() if missing.
std::vector<std::string> stageFiles(const std::string& prefix, int count)
{
    std::vector<std::string> files;
    for (int k = 0; k < count; ++k)
    {
        files.push_back(prefix + std::to_string(k) + ".ckpt");
    }
    return files;
}

bool allExist(const std::vector<std::string>& files)
{
    for (const auto& f : files)
    {
        if (!std::ifstream(f))
        {
            return false;
        }
    }
    return true;
}

constexpr double stageInterval = 0.05; // s of simulated time between states
constexpr int settlingStages = 9;      // 0 .. 0.4 s: poured state to rest
constexpr double restEnergy = 1e-7;    // J per particle: at rest (reached by 0.4 s)
constexpr int percolationStages = 8;   // 0 .. 0.35 s after the release
constexpr double percolationTime = 0.4;

void insertPacking(System& s)
{
    InsertionParams ip;
    ip.group = "packing";
    ip.count = 3000;
    ip.region.radius = 7.4 * D;
    ip.region.height = 40 * D;
    ip.seed = 1;
    s.insertRandom(ip);
}

/// The settling of the poured 3000 spheres at dt 2e-5 s, a state every
/// 0.05 s; the last one is the settled bed.
const std::vector<std::string>& settlingStateFiles()
{
    static const std::vector<std::string> files = []
    {
        auto f = stageFiles("settlingState", settlingStages);
        if (!allExist(f))
        {
            auto s = makeScene(2e-5, 2);
            insertPacking(*s);
            for (int k = 0; k < settlingStages; ++k)
            {
                if (k > 0)
                {
                    s->step(long(std::lround(stageInterval / 2e-5)));
                }
                if (k + 1 == settlingStages)
                {
                    // the bed at rest (as settle() stops)
                    s->settle(restEnergy, 2.0, 2000);
                }
                s->writeCheckpoint(f[std::size_t(k)]);
                std::fprintf(stderr, "settling state %d: t = %g s, kinetic energy per particle %g J\n", k, s->time(),
                    s->kineticEnergy() / 3000.0);
            }
        }
        return f;
    }();
    return files;
}

std::unique_ptr<System> fromCheckpoint(const std::string& file, double dt, int threads)
{
    auto s = makeScene(dt, threads);
    s->readCheckpoint(file);
    s->setTimeStep(dt);
    return s;
}

/// The settled bed: the last settling state.
std::unique_ptr<System> settledBed(double dt, int threads)
{
    return fromCheckpoint(settlingStateFiles().back(), dt, threads);
}

void addFines(System& s)
{
    // the preparation's placement: a cylinder 0.1 D above the bed's top
    PreparationStage stage;
    InsertionParams& ip = stage.insertion;
    ip.group = "fines";
    ip.count = 500;
    ip.region.radius = 0.5 * D;
    ip.region.height = 2 * D;
    ip.seed = 2;
    stage.regionAboveGroup = "packing";
    stage.regionGap = 0.1 * D;
    double top = 0;
    s.insertRandom(placedInsertion(s, stage, top));
}

/// The frozen-bed percolation at its release: the settled bed frozen and the
/// 500 fines above it, at dt 1e-5 s (the start of finesFrozenBed), cached
/// for benchmarks/sameState and advanceState.
const std::string& frozenReleaseStateFile()
{
    static const std::string file = []
    {
        const std::string f = stageFiles("finesFrozenState", 1).front();
        if (!allExist({f}))
        {
            auto s = settledBed(1e-5, 2);
            s->setTime(0);
            s->setGroupFrozen(s->groupIndex("packing"), true);
            addFines(*s);
            s->writeCheckpoint(f);
            std::fprintf(stderr, "frozen-bed release state: %zu particles\n", s->particles().size());
        }
        return f;
    }();
    return file;
}

/// The percolation of the 500 fines through the mobile bed at dt 1e-5 s,
/// a state every 0.05 s from the release.
const std::vector<std::string>& percolationStateFiles()
{
    static const std::vector<std::string> files = []
    {
        auto f = stageFiles("mobilePercolationState", percolationStages);
        if (!allExist(f))
        {
            auto s = settledBed(1e-5, 2);
            s->setTime(0);
            addFines(*s);
            for (int k = 0; k < percolationStages; ++k)
            {
                if (k > 0)
                {
                    s->step(long(std::lround(stageInterval / 1e-5)));
                }
                s->writeCheckpoint(f[std::size_t(k)]);
                std::fprintf(
                    stderr, "percolation state %d: t = %g s, %zu fines exited\n", k, s->time(), s->exits().size());
            }
        }
        return f;
    }();
    return files;
}

void report(benchmark::State& state, const System& s, long steps, double particleSteps, long builds, double pairs,
    double contacts, long allocs, double dt)
{
    // every run has the same counters (the CSV output needs them all)
    state.counters["wallSecondsPerSimulatedSecond"] =
        benchmark::Counter(double(steps) * dt, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    const double n = double(s.particles().size());
    state.SetItemsProcessed(std::int64_t(particleSteps));
    state.counters["particles"] = n;
    state.counters["bytesPerParticle"] = double(s.memoryBytes()) / n;
    state.counters["pairsPerParticle"] = pairs;
    state.counters["contactsPerParticle"] = contacts;
    state.counters["buildsPer1000Steps"] = 1000.0 * double(builds) / double(steps);
    state.counters["allocationsPerStep"] = double(allocs) / double(steps);
}

/// Advance every state by stepsPerState steps per iteration; the rate is
/// the average over the process sampled by the states.
void runStates(benchmark::State& state, const std::vector<std::string>& files, double dt, long stepsPerState)
{
    const int threads = int(state.range(0));
    std::vector<std::unique_ptr<System>> systems;
    for (const auto& f : files)
    {
        systems.push_back(fromCheckpoint(f, dt, threads));
        // a first neighbour-list build before timing (no change of state)
        systems.back()->invalidateNeighbours();
        systems.back()->step(1);
    }
    long steps = 0;
    long builds = 0;
    double particleSteps = 0;
    double pairs = 0;
    double contacts = 0;
    double n = 0;
    const long allocs0 = allocations.load();
    for (auto _ : state)
    {
        for (auto& s : systems)
        {
            const long b0 = s->stats().neighbourBuilds;
            const double np = double(s->particles().size());
            s->step(stepsPerState);
            steps += stepsPerState;
            builds += s->stats().neighbourBuilds - b0;
            particleSteps += np * double(stepsPerState);
            pairs += double(s->stats().neighbourPairs);
            contacts += double(s->stats().activeContacts);
            n += np;
        }
    }
    const long allocs = allocations.load() - allocs0;
    report(state, *systems.back(), steps, particleSteps, builds, pairs / n, contacts / n, allocs, dt);
}

void settling(benchmark::State& state)
{
    runStates(state, settlingStateFiles(), 1e-6, 500);
}

void denseBed(benchmark::State& state)
{
    runStates(state, {settlingStateFiles().back()}, 1e-6, 500);
}

void finesFrozenBed(benchmark::State& state)
{
    const int threads = int(state.range(0));
    const double dt = 1e-5;
    const long stepsPerRun = long(std::lround(percolationTime / dt));
    long steps = 0;
    long builds = 0;
    double particleSteps = 0;
    double pairs = 0;
    double contacts = 0;
    double n = 0;
    long allocs = 0;
    std::size_t exited = 0;
    std::unique_ptr<System> s;
    frozenReleaseStateFile(); // cached for sameState (the run below does not read it)
    for (auto _ : state)
    {
        state.PauseTiming();
        s = settledBed(dt, threads);
        s->setTime(0);
        s->setGroupFrozen(s->groupIndex("packing"), true);
        addFines(*s);
        s->step(1);
        const long b0 = s->stats().neighbourBuilds;
        const long a0 = allocations.load();
        state.ResumeTiming();
        // in chunks, to sample the particle count as fines leave
        for (long done = 0; done < stepsPerRun; done += 500)
        {
            const double np = double(s->particles().size());
            s->step(500);
            particleSteps += np * 500;
            pairs += double(s->stats().neighbourPairs);
            contacts += double(s->stats().activeContacts);
            n += np;
        }
        state.PauseTiming();
        steps += stepsPerRun;
        builds += s->stats().neighbourBuilds - b0;
        allocs += allocations.load() - a0;
        exited = s->exits().size();
        state.ResumeTiming();
    }
    report(state, *s, steps, particleSteps, builds, pairs / n, contacts / n, allocs, dt);
    std::fprintf(stderr, "finesFrozenBed: %zu fines left through the exit in %g s\n", exited, percolationTime);
}

void finesMobileBed(benchmark::State& state)
{
    runStates(state, percolationStateFiles(), 1e-6, 500);
}

/// A dense simple-cubic lattice of n spheres (spacing 0.999 D) in a box
/// under gravity: every neighbour in contact. order 0: the particles are
/// stored row by row (neighbours close in memory); 1: in a random order
/// (as a random insertion leaves them), which shows what memory order costs;
/// sort 1: demLib's spatial sorting on (the default), 0: off.
void latticeScaling(benchmark::State& state)
{
    const long n = long(state.range(0));
    const int threads = int(state.range(1));
    const bool shuffled = state.range(2) != 0;
    const bool sorted = state.range(3) != 0;
    const auto scene = latticeScene(n, threads, shuffled, sorted ? 1000 : 0);
    System& s = *scene;
    s.step(1);
    long steps = 0;
    const long b0 = s.stats().neighbourBuilds;
    const long a0 = allocations.load();
    // 10 steps an iteration from 1e6 particles on (a few seconds each)
    const long chunk = n >= 1000000 ? 10 : 100;
    for (auto _ : state)
    {
        s.step(chunk);
        steps += chunk;
    }
    const double np = double(s.particles().size());
    report(state, s, steps, np * double(steps), s.stats().neighbourBuilds - b0, double(s.stats().neighbourPairs) / np,
        double(s.stats().activeContacts) / np, allocations.load() - a0, 1e-6);
}

} // namespace

BENCHMARK(settling)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(denseBed)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(finesFrozenBed)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Arg(0)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(finesMobileBed)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(latticeScaling)
    ->ArgNames({"n", "threads", "shuffled", "sort"})
    ->ArgsProduct({{1000, 10000, 100000, 1000000}, {1, 2}, {0}, {1}})
    ->ArgsProduct({{100000, 1000000}, {1, 2}, {1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

BENCHMARK_MAIN();

// Count the heap allocations of the process (allocationsPerStep).
void* operator new(std::size_t size)
{
    allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size ? size : 1))
    {
        return p;
    }
    throw std::bad_alloc();
}

void operator delete(void* p) noexcept
{
    std::free(p);
}

void operator delete(void* p, std::size_t) noexcept
{
    std::free(p);
}
