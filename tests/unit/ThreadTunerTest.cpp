// dem::ThreadTuner, the choice behind simulation.threads 0, driven by
// made-up step times: windows alternate one thread and several, each at
// least windowSteps steps and windowSeconds long; the faster per step over
// the windows is kept for restFactor times the measurement (at least
// restSeconds), then measured again.
#include "demLib/ThreadTuner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

dem::ThreadTuner::Settings settings()
{
    dem::ThreadTuner::Settings s;
    s.windowSteps = 10;
    s.windowSeconds = 1e-3;
    s.windows = 4;
    s.restFactor = 10;
    s.restSeconds = 0.05;
    s.firstRestFactor = 0; // the usual rest from the first measurement on
    return s;
}

// Step the tuner as System::step does: pieces of stepsToRun, each timed at
// the given seconds per step of the count it ran on.
void run(dem::ThreadTuner& t, long steps, double oneSeconds, double severalSeconds)
{
    while (steps > 0)
    {
        const long k = t.stepsToRun(steps);
        ASSERT_GE(k, 1);
        ASSERT_LE(k, steps);
        t.record(k, double(k) * (t.threads() == 1 ? oneSeconds : severalSeconds));
        steps -= k;
    }
}

} // namespace

TEST(ThreadTuner, WindowsAlternateOneThreadAndSeveral)
{
    dem::ThreadTuner t(4, settings());
    EXPECT_TRUE(t.measuring());
    EXPECT_EQ(t.threads(), 1);
    // 1e-4 s a step: a window of 1e-3 s is 10 steps, its minimum
    EXPECT_EQ(t.stepsToRun(1000), 10);
    t.record(10, 1e-3);
    EXPECT_EQ(t.threads(), 4);
    // the second window's time is not known: its minimum count first
    EXPECT_EQ(t.stepsToRun(1000), 10);
    t.record(10, 0.5e-3); // half a window's time: 10 more steps at that rate
    EXPECT_EQ(t.threads(), 4);
    EXPECT_EQ(t.stepsToRun(1000), 10);
    t.record(10, 0.5e-3);
    EXPECT_EQ(t.threads(), 1);
    t.record(10, 1e-3);
    EXPECT_EQ(t.threads(), 4);
    t.record(20, 1e-3);
    EXPECT_FALSE(t.measuring());
    EXPECT_EQ(t.measurements(), 1);
    EXPECT_EQ(t.threads(), 4);
    EXPECT_DOUBLE_EQ(t.lastSpeedUp(), 2.0); // 1e-4 s a step against 0.5e-4
    EXPECT_EQ(t.stepsOn(0), 20);
    EXPECT_EQ(t.stepsOn(1), 40);
}

TEST(ThreadTuner, KeepsTheFasterCountThenMeasuresAgain)
{
    // times in powers of two, so that the sums of the rest are exact
    auto s = settings();
    s.windowSteps = 4;
    s.windowSeconds = std::ldexp(1.0, -7);
    s.restSeconds = 0.01;
    dem::ThreadTuner t(2, s);
    const double one = std::ldexp(1.0, -10);
    const double slower = 1.5 * one;
    // several threads slower: one kept (windows of 8 and 6 steps)
    while (t.measurements() == 0)
    {
        run(t, 1, one, slower);
    }
    EXPECT_EQ(t.stepsOn(0), 16);
    EXPECT_EQ(t.stepsOn(1), 12);
    EXPECT_EQ(t.threads(), 1);
    EXPECT_DOUBLE_EQ(t.lastSpeedUp(), 1.0 / 1.5);
    // kept for 10 times the measurement's 34 / 1024 s: 340 steps, then again
    run(t, 339, one, slower);
    EXPECT_FALSE(t.measuring());
    run(t, 1, one, slower);
    EXPECT_TRUE(t.measuring());
    EXPECT_EQ(t.threads(), 1);
    // the machine changed: several threads now twice as fast
    while (t.measurements() == 1)
    {
        run(t, 1, one, 0.5 * one);
    }
    EXPECT_EQ(t.threads(), 2);
    EXPECT_DOUBLE_EQ(t.lastSpeedUp(), 2.0);
}

TEST(ThreadTuner, LooksAgainSoonAfterItsFirstChoicesThenLessOften)
{
    // the rest after the first measurement at most firstRestFactor times
    // the measurement, then twice that after each further one, up to the
    // usual rest (restFactor times the measurement, at least restSeconds);
    // times in powers of two
    auto s = settings();
    s.windowSteps = 4;
    s.windowSeconds = std::ldexp(1.0, -7);
    s.restFactor = 1000;
    s.restSeconds = 0.01;
    s.firstRestFactor = 0.5;
    dem::ThreadTuner t(2, s);
    const double one = std::ldexp(1.0, -10);
    // a measurement of two windows of 8 steps on one thread and two of 16
    // on two (twice as fast), 1/128 s each: 1/32 s, whose usual rest is
    // 1000 times that
    const auto measure = [&]()
    {
        const int before = t.measurements();
        while (t.measurements() == before)
        {
            run(t, 1, one, 0.5 * one);
        }
        EXPECT_EQ(t.threads(), 2);
    };
    const auto restSteps = [&]()
    {
        long steps = 0;
        while (!t.measuring())
        {
            run(t, 1, one, 0.5 * one);
            ++steps;
        }
        return steps;
    };
    // half the measurement, 1/64 s, at 1/2048 s a step on two threads: 32
    // steps, then 64, 128
    measure();
    EXPECT_EQ(restSteps(), 32);
    measure();
    EXPECT_EQ(restSteps(), 64);
    measure();
    EXPECT_EQ(restSteps(), 128);
}

TEST(ThreadTuner, ShortCallsAddUpToAWindow)
{
    // the solver steps the DEM a few steps per gas step: windows span calls
    dem::ThreadTuner t(2, settings());
    for (int call = 0; call < 100; ++call)
    {
        run(t, 3, 1e-4, 2e-4);
    }
    EXPECT_EQ(t.measurements(), 1);
    EXPECT_EQ(t.threads(), 1);
    EXPECT_EQ(t.stepsOn(0) + t.stepsOn(1), 300);
}

TEST(ThreadTuner, OneCoreLeavesNothingToChoose)
{
    dem::ThreadTuner t(1, settings());
    EXPECT_FALSE(t.measuring());
    EXPECT_EQ(t.threads(), 1);
    EXPECT_EQ(t.stepsToRun(12345), 12345);
    t.record(12345, 1.0);
    EXPECT_EQ(t.measurements(), 0);
    EXPECT_EQ(t.stepsOn(0), 12345);
}
