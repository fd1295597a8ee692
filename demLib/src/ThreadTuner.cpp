#include "demLib/ThreadTuner.hpp"

#include <algorithm>
#include <cmath>

namespace dem
{

ThreadTuner::ThreadTuner(int several) : ThreadTuner(several, Settings()) {}

ThreadTuner::ThreadTuner(int several, Settings settings) : several_(std::max(1, several)), settings_(settings)
{
    settings_.windowSteps = std::max(1L, settings_.windowSteps);
    settings_.windows = std::max(2, settings_.windows + settings_.windows % 2);
    if (several_ > 1)
    {
        startMeasurement();
    }
    else
    {
        measuring_ = false;
    }
}

void ThreadTuner::startMeasurement()
{
    measuring_ = true;
    window_ = 0;
    choice_ = 0;
    windowSteps_ = 0;
    windowSeconds_ = 0;
    probeSteps_ = {};
    probeSeconds_ = {};
    measurementSeconds_ = 0;
}

long ThreadTuner::stepsToRun(long wanted) const
{
    wanted = std::max(1L, wanted);
    if (several_ <= 1)
    {
        return wanted;
    }
    const double secondsLeft = measuring_ ? settings_.windowSeconds - windowSeconds_ : restLeft_;
    long left = measuring_ ? settings_.windowSteps - windowSteps_ : 1;
    if (secondsPerStep_ > 0 && secondsLeft > 0)
    {
        const double byTime = std::ceil(secondsLeft / secondsPerStep_);
        left = std::max(left, byTime < double(wanted) ? long(byTime) : wanted);
    }
    return std::min(wanted, std::max(1L, left));
}

void ThreadTuner::record(long steps, double seconds)
{
    if (steps <= 0)
    {
        return;
    }
    seconds = std::max(0.0, seconds);
    stepsOn_[std::size_t(choice_)] += steps;
    if (several_ <= 1)
    {
        return;
    }
    secondsPerStep_ = seconds / double(steps);
    if (!measuring_)
    {
        restLeft_ -= seconds;
        if (restLeft_ <= 0)
        {
            startMeasurement();
            secondsPerStep_ = 0; // one thread's time is not known yet
        }
        return;
    }
    windowSteps_ += steps;
    windowSeconds_ += seconds;
    measurementSeconds_ += seconds;
    probeSteps_[std::size_t(choice_)] += steps;
    probeSeconds_[std::size_t(choice_)] += seconds;
    if (windowSteps_ < settings_.windowSteps || windowSeconds_ < settings_.windowSeconds)
    {
        return;
    }
    ++window_;
    windowSteps_ = 0;
    windowSeconds_ = 0;
    if (window_ < settings_.windows)
    {
        choice_ = window_ % 2;
        secondsPerStep_ = 0; // the other count's: measured afresh
        return;
    }
    const double one = probeSeconds_[0] / double(probeSteps_[0]);
    const double many = probeSeconds_[1] / double(probeSteps_[1]);
    lastSpeedUp_ = many > 0 ? one / many : 0;
    choice_ = many < one ? 1 : 0;
    secondsPerStep_ = choice_ == 1 ? many : one;
    measuring_ = false;
    ++measurements_;
    restLeft_ = std::max(settings_.restSeconds, settings_.restFactor * measurementSeconds_);
    if (settings_.firstRestFactor > 0)
    {
        restLeft_ = std::min(
            restLeft_, std::ldexp(settings_.firstRestFactor * measurementSeconds_, std::min(measurements_ - 1, 60)));
    }
}

} // namespace dem
