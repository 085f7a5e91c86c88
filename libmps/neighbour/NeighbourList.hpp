// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Neighbour list in compressed-row form: for each particle i that needs one (a "row"), the
//  particles j != i closer than radius, with their distance. Built once per stage at the
//  largest radius in use; operators with a smaller radius skip the farther entries. Rows are
//  filled in cell order, so the list, and every sum over it, is the same whatever the thread
//  count. The pairs stay in the buffer of the block of rows that found them (one buffer per
//  rowsPerBlock rows, kept between builds): gathering them into one array copied about 20 MB
//  per search at L/20, 3.5 % of a step.
#include "core/Types.hpp"
#include "neighbour/CellList.hpp"
#include "neighbour/Neighbour.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace mps
{
class NeighbourList
{
public:
    //- Rows for particles with hasRow[i] != 0; other rows stay empty.
    void build(const std::vector<Vector>& x, const CellList& cells, Scalar radius,
               const std::vector<char>& hasRow);

    //- The pairs of `from` with r < radius, each row's in its order and with its distances:
    //  exactly the pairs an operator of that radius takes from `from`, without a search. For
    //  operators with a smaller radius than the list's (the paper's re_lap 4.0 against 2.1 for
    //  the rest), which would otherwise walk pairs they all skip.
    void keepWithin(const NeighbourList& from, Scalar radius);

    //- Recomputes the stored distances after small moves of the particles (the pairs are kept).
    void updateDistances(const std::vector<Vector>& x);
    //- The same after only the particles with moved[i] != 0 moved: just their pairs.
    void updateDistances(const std::vector<Vector>& x, const std::vector<char>& moved);

    std::span<const Neighbour> operator[](std::size_t i) const
    {
        const std::size_t b = i / rowsPerBlock;
        const Neighbour* block = blockPairs_[b].data();
        return {block + begin_[i + b], block + begin_[i + b + 1]};
    }

    std::size_t size() const { return size_; }
    Scalar radius() const { return radius_; }

    static constexpr std::size_t rowsPerBlock = 512;

private:
    template<class FillRow>
    void fillBlocks(std::size_t n, Scalar radius, FillRow&& fillRow);
    template<class Predicate>
    void updateDistancesWhere(const std::vector<Vector>& x, Predicate&& update);

    Scalar radius_ = 0;
    std::size_t size_ = 0;
    //- Row i starts at begin_[i + i / rowsPerBlock] of its block's buffer (each block carries
    //  one extra entry, its end): begin_[i + b] and begin_[i + 1 + b] bound row i in block b.
    std::vector<std::uint32_t> begin_;
    //- One buffer per block of rows, kept between builds so steps do not allocate.
    std::vector<std::vector<Neighbour>> blockPairs_;
};
} // namespace mps
