// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Cell-linked list for the neighbour search: particles are binned into square (2D) or cubic
//  (3D) cells of side radius / cellsPerRadius, so every neighbour within radius of a particle
//  lies within cellsPerRadius cells of its own. Half-radius cells (5 x 5 x 5 around a particle)
//  test about 40 % fewer candidates than radius-sized ones (3 x 3 x 3). The binning is a stable counting sort; its
//  order() also serves to reorder the particles by cell, which keeps neighbours close in memory.
#include "core/Types.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace mps
{
//- The candidates of one row of cells along x: particle indices [first, last) in cell order.
struct CandidateRun
{
    const std::uint32_t* first;
    const std::uint32_t* last;
};

//- All the candidate runs around a position (at most 5 x 5 rows of cells), and their total.
struct CandidateRuns
{
    std::array<CandidateRun, 25> run;
    int count = 0;
    std::size_t candidates = 0;
};

class CellList
{
public:
    //- Bins x into cells over the bounding box of x. Throws RunTimeFault when the box would
    //  need an unreasonable number of cells (a particle thrown far away, or NaN positions).
    void build(const std::vector<Vector>& x, Scalar radius, int dimension);

    static constexpr int cellsPerRadius = 2;
    static_assert(std::tuple_size_v<decltype(CandidateRuns::run)> ==
                      (2 * cellsPerRadius + 1) * (2 * cellsPerRadius + 1),
                  "a run for each row of cells around a particle");

    //- Particle indices sorted by cell (stable): a permutation of 0..n-1.
    const std::vector<std::uint32_t>& order() const { return sorted_; }

    //- Calls f(j) for every particle j in the cells around position xi (xi's own included).
    template<class Function>
    void forEachCandidate(const Vector& xi, Function&& f) const
    {
        forEachCandidateRun(xi, [&](const std::uint32_t* first, const std::uint32_t* last)
        {
            for (const std::uint32_t* p = first; p < last; ++p)
            {
                f(*p);
            }
        });
    }

    //- Calls f(first, last) for each run [first, last) of particle indices, in cell order, that
    //  together hold the candidates of forEachCandidate (one run per row of cells along x).
    template<class Function>
    void forEachCandidateRun(const Vector& xi, Function&& f) const
    {
        forEachRowOfCells(xi, [&](std::size_t firstCell, std::size_t lastCell)
        {
            f(sorted_.data() + cellStart_[firstCell], sorted_.data() + cellStart_[lastCell + 1]);
        });
    }

    //- The runs of forEachCandidateRun as a list: for loops that cannot take a lambda (the
    //  vector search, compiled for another instruction set than its caller).
    CandidateRuns candidateRuns(const Vector& xi) const
    {
        CandidateRuns runs;
        forEachCandidateRun(xi, [&](const std::uint32_t* first, const std::uint32_t* last)
        {
            runs.run[runs.count++] = {first, last};
            runs.candidates += static_cast<std::size_t>(last - first);
        });
        return runs;
    }

private:
    //- Calls f(first, last) for each run of cells along x around position xi.
    template<class Function>
    void forEachRowOfCells(const Vector& xi, Function&& f) const
    {
        const std::array<int, 3> c = cellCoordinates(xi);
        constexpr int reach = cellsPerRadius;
        const int kLow = dimension_ == 3 ? -reach : 0;
        const int kHigh = dimension_ == 3 ? reach : 0;
        for (int dk = kLow; dk <= kHigh; ++dk)
        {
            const int k = c[2] + dk;
            if (k < 0 || k >= size_[2])
            {
                continue;
            }
            for (int dj = -reach; dj <= reach; ++dj)
            {
                const int j = c[1] + dj;
                if (j < 0 || j >= size_[1])
                {
                    continue;
                }
                // The cells along x are contiguous in the sorted array.
                const int iLow = std::max(c[0] - reach, 0);
                const int iHigh = std::min(c[0] + reach, size_[0] - 1);
                f(cellIndex(iLow, j, k), cellIndex(iHigh, j, k));
            }
        }
    }

public:

    //- Marks the cells holding at least one particle with flag[i] != 0.
    void markCells(const std::vector<char>& flag);
    //- True when a cell around x (its own included) was marked: then a marked particle may
    //  lie within one cell size of x; otherwise none does. A row of cells along x holds a
    //  marked one when the counts of marked cells before its two ends differ: 25 lookups
    //  instead of 125, for every wall particle of every step.
    bool markedAround(const Vector& x) const
    {
        bool found = false;
        forEachRowOfCells(x, [&](std::size_t firstCell, std::size_t lastCell)
        {
            found = found || markedBefore_[lastCell + 1] != markedBefore_[firstCell];
        });
        return found;
    }

    //- After the particles were reordered by order(), particle k is the k-th in cell order.
    void adoptCellOrder();

    std::size_t cellCount() const { return cellStart_.empty() ? 0 : cellStart_.size() - 1; }

private:
    std::array<int, 3> cellCoordinates(const Vector& x) const;
    std::size_t cellIndex(int i, int j, int k) const
    {
        return (static_cast<std::size_t>(k) * size_[1] + j) * size_[0] + i;
    }

    int dimension_ = 3;
    Scalar cellSize_ = 1;
    Vector origin_ = Vector::Zero();
    std::array<int, 3> size_{1, 1, 1};
    std::vector<std::uint32_t> cellOf_;
    std::vector<std::uint32_t> cellStart_;
    std::vector<std::uint32_t> sorted_;
    std::vector<std::uint32_t> fill_;
    std::vector<char> marked_; // a cell holds a flagged particle (markedBefore_ sums it)
    std::vector<std::uint32_t> markedBefore_; // marked cells before each cell (cellCount + 1)
};
} // namespace mps
