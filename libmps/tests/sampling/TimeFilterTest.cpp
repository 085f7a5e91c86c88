// SPDX-License-Identifier: GPL-3.0-or-later
//- The probes' time filter (sampling/TimeFilter.hpp), a first-order low-pass: off it passes the
//  samples through; a step comes out as 1 - exp(-t / tau) at every sample time whatever their
//  spacing; a constant stays constant; and the step-to-step oscillation of MPS pressure,
//  +-1 on alternate steps, is damped to the analytic alpha / (2 - alpha).
#include "sampling/TimeFilter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
TEST(TimeFilter, offPassesTheSamplesThrough)
{
    mps::TimeFilter filter;
    EXPECT_FALSE(filter.active());
    EXPECT_EQ(filter.apply(0.0, {3.0, -1.0}), (std::vector<double>{3.0, -1.0}));
    EXPECT_EQ(filter.apply(0.1, {5.0, 2.0}), (std::vector<double>{5.0, 2.0}));
}

TEST(TimeFilter, stepResponseIsExactForUnevenSampleTimes)
{
    constexpr double tau = 0.002;
    mps::TimeFilter filter(tau);
    EXPECT_EQ(filter.apply(0.0, {0.0, 7.0}), (std::vector<double>{0.0, 7.0}));
    // Adaptive steps: the spacing changes from sample to sample.
    double t = 0;
    for (const double dt : {1e-4, 3e-4, 2.5e-4, 1e-3, 5e-5, 2e-3, 7e-4})
    {
        t += dt;
        const std::vector<double> y = filter.apply(t, {1.0, 7.0});
        EXPECT_NEAR(y[0], 1 - std::exp(-t / tau), 1e-12) << "t = " << t;
        EXPECT_NEAR(y[1], 7.0, 1e-12) << "a constant column";
    }
}

TEST(TimeFilter, dampsTheStepToStepOscillation)
{
    constexpr double dt = 1e-4;
    constexpr double tau = 10 * dt;
    const double alpha = 1 - std::exp(-dt / tau);
    mps::TimeFilter filter(tau);
    std::vector<double> y;
    for (int k = 0; k <= 400; ++k) // 40 tau: the start has died out to exp(-40)
    {
        y = filter.apply(k * dt, {k % 2 == 0 ? 1.0 : -1.0});
    }
    // Steady state y_k = A (-1)^k with A = (1 - alpha)(-A) + alpha: A = alpha / (2 - alpha).
    EXPECT_NEAR(y[0], alpha / (2 - alpha), 1e-12);
    EXPECT_LT(y[0], 0.06); // 0.0500 for tau = 10 dt: the oscillation is cut twentyfold
}
} // namespace
