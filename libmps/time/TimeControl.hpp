// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Time stepping of a run, from system/controlDict:
//    fixed dt       deltaT only: every step takes deltaT
//    adaptive dt    maxCo given: dt = min(deltaT, maxCo l0 / |u|max), the Courant limit of
//                   the fastest fluid particle; deltaT is then the largest step allowed
//  Steps are shortened to land exactly on write times and on endTime. Write times are the
//  multiples of writeInterval, so a restart from any written time steps as the first run did.
//
//  Example (system/controlDict)
//      endTime: 1.0
//      deltaT: 5.0e-4
//      maxCo: 0.2          # optional
//      writeInterval: 0.05
#include "dictionary/Dictionary.hpp"

#include <optional>

namespace mps
{
class TimeControl
{
public:
    TimeControl(const Dictionary& controlDict, double startTime);

    bool running() const;
    double time() const { return time_; }
    long step() const { return step_; }
    double endTime() const { return endTime_; }
    double deltaT() const { return deltaT_; }
    std::optional<double> maxCo() const { return maxCo_; }
    double writeInterval() const { return writeInterval_; }

    //- The next step's dt for the fastest fluid speed; l0 is the particle spacing.
    double nextDeltaT(double maxSpeed, double l0) const;
    //- Advances time by dt (as returned by nextDeltaT).
    void advance(double dt);
    //- True when the last advance landed on a write time (or on endTime).
    bool writeTime() const { return writeTime_; }

private:
    double nextWriteTime() const;

    double startTime_;
    double endTime_;
    double deltaT_;
    std::optional<double> maxCo_;
    double writeInterval_;
    double time_;
    long step_ = 0;
    bool writeTime_ = false;
};
} // namespace mps
