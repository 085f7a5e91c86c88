// SPDX-License-Identifier: GPL-3.0-or-later
#include "operators/MpsParameters.hpp"

#include <algorithm>

namespace mps
{
Scalar MpsParameters::largestRadius() const
{
    return std::max({reNumberDensity, reGradient, reLaplacian});
}
} // namespace mps
