// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/stoppingTest.hpp"

#include "core/Parallel.hpp"

#include <algorithm>
#include <limits>

namespace mps
{
StoppingTest stoppingTest(const Eigen::VectorXd& b, double tolerance)
{
    const std::size_t m = static_cast<std::size_t>(b.size());
    const double bNorm2 = parallelSum(m, [&](std::size_t k) { return b[k] * b[k]; });
    // The floor keeps a tiny b from asking for a residual below what a double can hold
    // (Eigen's considerAsZero).
    return {bNorm2, std::max(tolerance * tolerance * bNorm2, std::numeric_limits<double>::min())};
}
} // namespace mps
