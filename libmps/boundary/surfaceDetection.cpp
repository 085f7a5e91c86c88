// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary/surfaceDetection.hpp"

#include "core/Parallel.hpp"

namespace mps
{
const std::vector<std::string>& surfaceDetectionNames()
{
    static const std::vector<std::string> names{"numberDensity"};
    return names;
}

std::size_t detectSurface(const std::vector<Scalar>& n, Scalar beta, Scalar n0,
                          const std::vector<char>& candidate, std::vector<char>& isSurface)
{
    const Scalar threshold = beta * n0;
    isSurface.resize(n.size());
    return static_cast<std::size_t>(parallelSum(n.size(), [&](std::size_t i)
    {
        isSurface[i] = candidate[i] && n[i] < threshold;
        return double(isSurface[i]);
    }));
}
} // namespace mps
