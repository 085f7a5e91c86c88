// SPDX-License-Identifier: GPL-3.0-or-later
#include "operators/numberDensity.hpp"

#include "core/Parallel.hpp"

namespace mps
{
void numberDensity(const NeighbourList& neighbours, Scalar re, const std::vector<char>& hasRow,
                   std::vector<Scalar>& n)
{
    parallelFor(neighbours.size(), [&](std::size_t i)
    {
        if (hasRow[i])
        {
            n[i] = numberDensity(neighbours[i], re);
        }
    });
}
} // namespace mps
