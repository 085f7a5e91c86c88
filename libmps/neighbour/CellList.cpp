// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbour/CellList.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Parallel.hpp"

#include <algorithm>
#include <cmath>

namespace mps
{
namespace
{
//- Beyond this many cells the particle cloud has exploded; stop rather than exhaust memory.
constexpr double maximumCells = 2.0e8;
} // namespace

std::array<int, 3> CellList::cellCoordinates(const Vector& x) const
{
    std::array<int, 3> c{0, 0, 0};
    for (int d = 0; d < dimension_; ++d)
    {
        const int index = static_cast<int>((x[d] - origin_[d]) / cellSize_);
        c[d] = std::clamp(index, 0, size_[d] - 1);
    }
    return c;
}

void CellList::build(const std::vector<Vector>& x, Scalar radius, int dimension)
{
    const Scalar cellSize = radius / cellsPerRadius;
    dimension_ = dimension;
    cellSize_ = cellSize;
    const std::size_t n = x.size();
    Vector low = Vector::Constant(0), high = Vector::Constant(0);
    if (n > 0)
    {
        for (int d = 0; d < 3; ++d)
        {
            low[d] = -parallelMax(n, [&](std::size_t i) { return -x[i][d]; });
            high[d] = parallelMax(n, [&](std::size_t i) { return x[i][d]; });
        }
    }
    double cells = 1;
    for (int d = 0; d < 3; ++d)
    {
        const double extent = d < dimension ? (high[d] - low[d]) / cellSize : 0.0;
        if (!std::isfinite(extent) || extent * cells > maximumCells)
        {
            throw RunTimeFault(format("neighbour search: particle cloud spans %g x %g x %g m, "
                                      "too large for cells of %g m (positions not finite, or "
                                      "particles thrown far away)",
                                      high[0] - low[0], high[1] - low[1], high[2] - low[2],
                                      cellSize));
        }
        size_[d] = static_cast<int>(extent) + 1;
        cells *= size_[d];
    }
    origin_ = low;

    cellOf_.resize(n);
    parallelFor(n, [&](std::size_t i)
    {
        const auto c = cellCoordinates(x[i]);
        cellOf_[i] = static_cast<std::uint32_t>(cellIndex(c[0], c[1], c[2]));
    });
    // Stable counting sort of particle indices by cell.
    cellStart_.assign(static_cast<std::size_t>(cells) + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        ++cellStart_[cellOf_[i] + 1];
    }
    for (std::size_t c = 1; c < cellStart_.size(); ++c)
    {
        cellStart_[c] += cellStart_[c - 1];
    }
    sorted_.resize(n);
    fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
    fill_.resize(std::max(fill_.size(), n));
    for (std::size_t i = 0; i < n; ++i)
    {
        sorted_[fill_[cellOf_[i]]++] = static_cast<std::uint32_t>(i);
    }
}
void CellList::markCells(const std::vector<char>& flag)
{
    // Cell by cell over the sorted particles, so that each cell is written by one thread.
    marked_.resize(cellCount());
    parallelFor(cellCount(), [&](std::size_t cell)
    {
        char any = 0;
        for (std::size_t s = cellStart_[cell]; s < cellStart_[cell + 1]; ++s)
        {
            any |= flag[sorted_[s]] != 0;
        }
        marked_[cell] = any;
    });
    // Serial: one add a cell, some 1e5 cells at L/20.
    markedBefore_.resize(cellCount() + 1);
    markedBefore_[0] = 0;
    for (std::size_t cell = 0; cell < cellCount(); ++cell)
    {
        markedBefore_[cell + 1] = markedBefore_[cell] + static_cast<std::uint32_t>(marked_[cell]);
    }
}

void CellList::adoptCellOrder()
{
    parallelFor(sorted_.size(), [&](std::size_t s) { fill_[s] = cellOf_[sorted_[s]]; });
    parallelFor(sorted_.size(), [&](std::size_t s)
    {
        sorted_[s] = static_cast<std::uint32_t>(s);
        cellOf_[s] = fill_[s];
    });
}
} // namespace mps
