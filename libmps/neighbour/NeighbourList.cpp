// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbour/NeighbourList.hpp"

#include "core/Parallel.hpp"

#include <algorithm>
#include <cmath>

namespace mps
{
void NeighbourList::build(const std::vector<Vector>& x, const CellList& cells, Scalar radius,
                          const std::vector<char>& hasRow)
{
    radius_ = radius;
    const std::size_t n = x.size();
    size_ = n;
    const std::size_t blocks = (n + rowsPerBlock - 1) / rowsPerBlock;
    blockPairs_.resize(blocks);
    begin_.resize(n + blocks);
    const Scalar radius2 = radius * radius;

    // Each block of rows searches into its own buffer, which then holds its rows.
    parallelFor(blocks, [&](std::size_t b)
    {
        // Filled through a vector on this thread's stack, swapped in and out: the headers of
        // blockPairs_ share cache lines, and the threads work on neighbouring blocks, so
        // push_back on blockPairs_[b] itself wrote a line the other thread was writing too
        // (false sharing: the search took 50 % more processor time on 2 threads than on 1).
        std::vector<Neighbour> buffer;
        buffer.swap(blockPairs_[b]);
        buffer.clear();
        const std::size_t end = std::min(n, (b + 1) * rowsPerBlock);
        for (std::size_t i = b * rowsPerBlock; i < end; ++i)
        {
            begin_[i + b] = static_cast<std::uint32_t>(buffer.size());
            if (!hasRow[i])
            {
                continue;
            }
            const Vector xi = x[i];
            cells.forEachCandidate(xi, [&](std::uint32_t j)
            {
                const Scalar r2 = (x[j] - xi).squaredNorm();
                if (r2 < radius2 && j != i)
                {
                    buffer.push_back({j, std::sqrt(r2)});
                }
            });
        }
        begin_[end + b] = static_cast<std::uint32_t>(buffer.size());
        buffer.swap(blockPairs_[b]);
    });
}

void NeighbourList::updateDistances(const std::vector<Vector>& x)
{
    parallelFor(size(), [&](std::size_t i)
    {
        const std::size_t b = i / rowsPerBlock;
        Neighbour* block = blockPairs_[b].data();
        for (std::size_t e = begin_[i + b]; e < begin_[i + b + 1]; ++e)
        {
            block[e].r = (x[block[e].j] - x[i]).norm();
        }
    });
}
} // namespace mps
