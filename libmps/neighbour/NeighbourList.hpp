// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Neighbour list in compressed-row form: for each particle i that needs one (a "row"), the
//  particles j != i closer than radius, with their distance. Built once per stage at the
//  largest radius in use; operators with a smaller radius skip the farther entries. Rows are
//  filled in cell order, so the list, and every sum over it, is the same whatever the thread
//  count.
#include "core/Types.hpp"
#include "neighbour/CellList.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace mps
{
struct Neighbour
{
    std::uint32_t j;
    Scalar r;
};

class NeighbourList
{
public:
    //- Rows for particles with hasRow[i] != 0; other rows stay empty.
    void build(const std::vector<Vector>& x, const CellList& cells, Scalar radius,
               const std::vector<char>& hasRow);

    //- Recomputes the stored distances after small moves of the particles (the pairs are kept).
    void updateDistances(const std::vector<Vector>& x);

    std::span<const Neighbour> operator[](std::size_t i) const
    {
        return {pairs_.data() + offset_[i], pairs_.data() + offset_[i + 1]};
    }

    std::size_t size() const { return offset_.empty() ? 0 : offset_.size() - 1; }
    std::size_t pairCount() const { return pairs_.size(); }
    Scalar radius() const { return radius_; }

private:
    Scalar radius_ = 0;
    std::vector<std::size_t> offset_;
    std::vector<Neighbour> pairs_;
    //- One buffer per block of rows, kept between builds so steps do not allocate.
    std::vector<std::vector<Neighbour>> blockPairs_;
};
} // namespace mps
