// SPDX-License-Identifier: GPL-3.0-or-later
#include "time/TimeControl.hpp"

#include <algorithm>
#include <cmath>

namespace mps
{
namespace
{
//- Times closer than this fraction of deltaT are the same time (guards round-off in t += dt).
constexpr double timeTolerance = 1.0e-6;
} // namespace

TimeControl::TimeControl(const Dictionary& dict, double startTime)
    : startTime_(startTime),
      endTime_(dict.get<double>("endTime", positive())),
      deltaT_(dict.get<double>("deltaT", positive())),
      writeInterval_(dict.get<double>("writeInterval", positive())),
      time_(startTime)
{
    if (dict.found("maxCo"))
    {
        maxCo_ = dict.get<double>("maxCo", openInterval(0, 1));
    }
}

bool TimeControl::running() const { return time_ < endTime_ - timeTolerance * deltaT_; }

double TimeControl::nextWriteTime() const
{
    // The first multiple of writeInterval after the present time.
    const double k = std::floor(time_ / writeInterval_ + timeTolerance) + 1;
    return std::min(k * writeInterval_, endTime_);
}

double TimeControl::nextDeltaT(double maxSpeed, double l0) const
{
    double dt = deltaT_;
    if (maxCo_ && maxSpeed > 0)
    {
        dt = std::min(dt, *maxCo_ * l0 / maxSpeed);
    }
    // Land on the next write time in equal steps rather than with one sliver of a step.
    const double remaining = nextWriteTime() - time_;
    const double steps = std::ceil(remaining / dt - timeTolerance);
    return remaining / std::max(steps, 1.0);
}

void TimeControl::advance(double dt)
{
    const double target = nextWriteTime();
    time_ += dt;
    ++step_;
    writeTime_ = std::abs(time_ - target) < timeTolerance * dt;
    if (writeTime_)
    {
        time_ = target; // exact, so folder names and restarts see the same number
    }
}
} // namespace mps
