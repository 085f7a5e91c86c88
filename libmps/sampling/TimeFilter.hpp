// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The optional time filter of a probe set (`timeFilter: tau`, in s): a first-order low-pass
//  (exponential moving average) of every column over the sample times,
//      y_k = y_{k-1} + (1 - exp(-(t_k - t_{k-1}) / tau)) (x_k - y_{k-1}),   y_0 = x_0,
//  which is exact for any spacing of the samples (adaptive dt, every-N-step sampling). It damps
//  the step-to-step pressure oscillation of MPS (periods of a few dt) and keeps an impact peak
//  longer than tau. The filtered value depends on which times were sampled: mpsSample over the
//  written times filters a coarser series than the in-run sampler, so compare raw values
//  (tau = 0, the default) when checking one against the other.
//
//  Example (any set of system/sampleDict)
//      timeFilter: 0.002
#include <cmath>
#include <optional>
#include <vector>

namespace mps
{
class TimeFilter
{
public:
    explicit TimeFilter(double tau = 0) : tau_(tau) {}

    bool active() const { return tau_ > 0; }

    std::vector<double> apply(double time, const std::vector<double>& values)
    {
        if (!active())
        {
            return values;
        }
        if (!lastTime_ || state_.size() != values.size())
        {
            state_ = values;
        }
        else
        {
            const double alpha = 1 - std::exp(-(time - *lastTime_) / tau_);
            for (std::size_t k = 0; k < values.size(); ++k)
            {
                state_[k] += alpha * (values[k] - state_[k]);
            }
        }
        lastTime_ = time;
        return state_;
    }

private:
    double tau_;
    std::optional<double> lastTime_;
    std::vector<double> state_;
};
} // namespace mps
