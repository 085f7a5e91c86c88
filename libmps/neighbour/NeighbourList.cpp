// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbour/NeighbourList.hpp"

#include "core/Parallel.hpp"

#include <algorithm>
#include <cmath>

namespace mps
{
namespace
{
constexpr std::size_t rowsPerBlock = 512;
}

void NeighbourList::build(const std::vector<Vector>& x, const CellList& cells, Scalar radius,
                          const std::vector<char>& hasRow)
{
    radius_ = radius;
    const std::size_t n = x.size();
    const std::size_t blocks = (n + rowsPerBlock - 1) / rowsPerBlock;
    blockPairs_.resize(blocks);
    offset_.assign(n + 1, 0);
    const Scalar radius2 = radius * radius;

    // Pass 1: each block of rows searches into its own buffer and records row lengths.
    parallelFor(blocks, [&](std::size_t b)
    {
        auto& buffer = blockPairs_[b];
        buffer.clear();
        const std::size_t end = std::min(n, (b + 1) * rowsPerBlock);
        for (std::size_t i = b * rowsPerBlock; i < end; ++i)
        {
            if (!hasRow[i])
            {
                continue;
            }
            const Vector xi = x[i];
            const std::size_t before = buffer.size();
            cells.forEachCandidate(xi, [&](std::uint32_t j)
            {
                const Scalar r2 = (x[j] - xi).squaredNorm();
                if (r2 < radius2 && j != i)
                {
                    buffer.push_back({j, std::sqrt(r2)});
                }
            });
            offset_[i + 1] = buffer.size() - before;
        }
    });
    for (std::size_t i = 0; i < n; ++i)
    {
        offset_[i + 1] += offset_[i];
    }
    // Pass 2: copy the blocks into place.
    pairs_.resize(offset_[n]);
    parallelFor(blocks, [&](std::size_t b)
    {
        const std::size_t first = offset_[b * rowsPerBlock];
        std::copy(blockPairs_[b].begin(), blockPairs_[b].end(), pairs_.begin() + first);
    });
}
void NeighbourList::updateDistances(const std::vector<Vector>& x)
{
    parallelFor(size(), [&](std::size_t i)
    {
        for (std::size_t e = offset_[i]; e < offset_[i + 1]; ++e)
        {
            pairs_[e].r = (x[pairs_[e].j] - x[i]).norm();
        }
    });
}
} // namespace mps
