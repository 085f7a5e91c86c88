// SPDX-License-Identifier: GPL-3.0-or-later
//- Free surface by neighbour count (surfaceDetection.hpp): N_i < beta N0.
#include "boundary/surfaceDetection.hpp"

#include "core/Parallel.hpp"

#include <cmath>

namespace mps
{
int latticeNeighbourCount(int dimension, Scalar l0, Scalar re)
{
    const int reach = static_cast<int>(std::ceil(re / l0));
    const int kReach = dimension == 3 ? reach : 0;
    int count = 0;
    for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j)
            for (int k = -kReach; k <= kReach; ++k)
            {
                const Scalar r = l0 * std::sqrt(Scalar(i * i + j * j + k * k));
                count += r > 0 && r < re;
            }
    return count;
}

std::size_t detectSurfaceByNeighbourCount(const NeighbourList& neighbours, Scalar beta,
                                          const MpsParameters& parameters,
                                          const std::vector<char>& candidate,
                                          std::vector<char>& isSurface)
{
    const Scalar re = parameters.reNumberDensity;
    const Scalar threshold =
        beta * latticeNeighbourCount(parameters.dimension, parameters.l0, re);
    isSurface.resize(candidate.size());
    return static_cast<std::size_t>(parallelSum(candidate.size(), [&](std::size_t i)
    {
        isSurface[i] = 0;
        if (!candidate[i])
        {
            return 0.0;
        }
        int count = 0;
        for (const Neighbour& nb : neighbours[i])
        {
            count += nb.r < re;
        }
        isSurface[i] = count < threshold;
        return double(isSurface[i]);
    }));
}
} // namespace mps
