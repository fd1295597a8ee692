#pragma once
// The choice between one thread and several for a run whose result does not
// depend on the count (demLib's time step): the two are timed in short
// windows of steps, alternated (one, several, one, several), and the faster
// per step is kept for a while, then timed again. The machine decides, not a
// particle count: on a virtual machine whose cores sit near or far from each
// other on the host (docs/performance.md, Two threads) the same run can gain
// from a second thread for minutes and lose from it the next.

#include <array>

namespace dem
{

class ThreadTuner
{
public:
    struct Settings
    {
        /// a window lasts at least this many steps and seconds (long
        /// enough for several neighbour-list builds and many timer ticks)
        long windowSteps = 32;
        double windowSeconds = 0.004;
        /// windows per measurement, alternated one / several (even)
        int windows = 4;
        /// the faster count is kept for restFactor times the measurement's
        /// own time, and at least restSeconds, of stepping
        double restFactor = 50;
        double restSeconds = 1.0;
        /// but after the first measurement for at most firstRestFactor times
        /// it, after the second for twice that, and so on (0: no such
        /// limit): the first steps of a run (a bed at its release, its
        /// particles not yet in contact) need not cost what the later ones
        /// do, so the choice made on them is looked at again soon
        double firstRestFactor = 4;
    };

    /// several: the count set against one (the OpenMP maximum); 1 or less
    /// means there is nothing to choose and threads() stays 1.
    explicit ThreadTuner(int several);
    ThreadTuner(int several, Settings settings);

    /// The thread count for the next steps.
    int threads() const { return choice_ == 0 ? 1 : several_; }
    /// How many of `wanted` steps to run on threads() before the next
    /// record(): the rest of the current window or period, at least 1.
    long stepsToRun(long wanted) const;
    /// steps run on threads() in seconds of wall time.
    void record(long steps, double seconds);

    /// for the log
    bool measuring() const { return measuring_; }
    int several() const { return several_; }
    int measurements() const { return measurements_; }
    /// One thread's time per step over several's at the last measurement
    /// (above 1: several are faster); 0 before the first.
    double lastSpeedUp() const { return lastSpeedUp_; }
    /// Steps run so far on one thread (0) and on several (1), windows included.
    long stepsOn(int which) const { return stepsOn_[which == 0 ? 0 : 1]; }

private:
    void startMeasurement();
    int several_;
    Settings settings_;
    bool measuring_ = true;
    int choice_ = 0; ///< 0: one thread, 1: several
    int window_ = 0; ///< index of the current window in the measurement
    long windowSteps_ = 0;
    double windowSeconds_ = 0;
    std::array<long, 2> probeSteps_{};
    std::array<double, 2> probeSeconds_{};
    double measurementSeconds_ = 0;
    double restLeft_ = 0;       ///< seconds of stepping until the next measurement
    double secondsPerStep_ = 0; ///< of the current count, for stepsToRun
    int measurements_ = 0;
    double lastSpeedUp_ = 0;
    std::array<long, 2> stepsOn_{};
};

} // namespace dem
