// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbour/NeighbourList.hpp"

#include "core/Parallel.hpp"
#include "neighbour/neighboursInReach.hpp"

#include <algorithm>

namespace mps
{
//- Sizes the list for n particles and fills its blocks of rows in parallel, each into its own
//  buffer, which then holds its rows: fillRow(i, buffer, used) appends row i's pairs at
//  buffer[used], growing the buffer as it needs, and moves used on.
template<class FillRow>
void NeighbourList::fillBlocks(std::size_t n, Scalar radius, FillRow&& fillRow)
{
    radius_ = radius;
    size_ = n;
    const std::size_t blocks = (n + rowsPerBlock - 1) / rowsPerBlock;
    blockPairs_.resize(blocks);
    begin_.resize(n + blocks);
    parallelFor(blocks, [&](std::size_t b)
    {
        // Filled through a vector on this thread's stack, swapped in and out: the headers of
        // blockPairs_ share cache lines, and the threads work on neighbouring blocks, so
        // push_back on blockPairs_[b] itself wrote a line the other thread was writing too
        // (false sharing: the search took 50 % more processor time on 2 threads than on 1).
        std::vector<Neighbour> buffer;
        buffer.swap(blockPairs_[b]);
        std::size_t used = 0; // the buffer keeps its size between builds; begin_ says what is used
        const std::size_t end = std::min(n, (b + 1) * rowsPerBlock);
        for (std::size_t i = b * rowsPerBlock; i < end; ++i)
        {
            begin_[i + b] = static_cast<std::uint32_t>(used);
            fillRow(i, buffer, used);
        }
        begin_[end + b] = static_cast<std::uint32_t>(used);
        buffer.swap(blockPairs_[b]);
    });
}

namespace
{
//- Room in buffer for `more` entries after the first `used`.
void reserveAfter(std::vector<Neighbour>& buffer, std::size_t used, std::size_t more)
{
    if (used + more > buffer.size())
    {
        buffer.resize(2 * (used + more));
    }
}
} // namespace

void NeighbourList::build(const std::vector<Vector>& x, const CellList& cells, Scalar radius,
                          const std::vector<char>& hasRow)
{
    const Scalar radius2 = radius * radius;
    const NeighboursInReach neighboursInReach = fastestNeighboursInReach(x.size());
    fillBlocks(x.size(), radius,
               [&](std::size_t i, std::vector<Neighbour>& buffer, std::size_t& used)
    {
        if (!hasRow[i])
        {
            return;
        }
        const CandidateRuns runs = cells.candidateRuns(x[i]);
        reserveAfter(buffer, used, runs.candidates + neighboursInReachSlack);
        Neighbour* const rowBegin = buffer.data() + used;
        used += static_cast<std::size_t>(
            neighboursInReach(x.data(), static_cast<std::uint32_t>(i), radius2, runs, rowBegin) -
            rowBegin);
    });
}

void NeighbourList::keepWithin(const NeighbourList& from, Scalar radius)
{
    fillBlocks(from.size(), radius,
               [&](std::size_t i, std::vector<Neighbour>& buffer, std::size_t& used)
    {
        const std::span<const Neighbour> row = from[i];
        reserveAfter(buffer, used, row.size());
        for (const Neighbour& nb : row)
        {
            buffer[used] = nb;
            used += nb.r < radius;
        }
    });
}

//- Recomputes the distance of every pair (i, j) for which update(i, j) holds.
template<class Predicate>
void NeighbourList::updateDistancesWhere(const std::vector<Vector>& x, Predicate&& update)
{
    parallelFor(size(), [&](std::size_t i)
    {
        const std::size_t b = i / rowsPerBlock;
        Neighbour* block = blockPairs_[b].data();
        for (std::size_t e = begin_[i + b]; e < begin_[i + b + 1]; ++e)
        {
            if (update(i, block[e].j))
            {
                block[e].r = (x[block[e].j] - x[i]).norm();
            }
        }
    });
}

void NeighbourList::updateDistances(const std::vector<Vector>& x, const std::vector<char>& moved)
{
    updateDistancesWhere(x, [&](std::size_t i, std::uint32_t j) { return moved[i] || moved[j]; });
}

void NeighbourList::updateDistances(const std::vector<Vector>& x)
{
    updateDistancesWhere(x, [](std::size_t, std::uint32_t) { return true; });
}
} // namespace mps
