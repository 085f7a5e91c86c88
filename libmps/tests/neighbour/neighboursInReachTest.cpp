// SPDX-License-Identifier: GPL-3.0-or-later
//- The neighbour search's vector version (AVX-512) finds the same pairs as the portable one, in
//  the same order and with the same distances bit for bit, on runs of every length (short rows
//  of cells at the solver's radius, long ones at five times it, a partial last group of eight),
//  with candidates at exactly the radius, in 3D and 2D, in cell order and not. Skipped on a
//  processor without AVX-512.
#include "neighbour/neighboursInReach.hpp"

#include "JitteredLattice.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace
{
using mps::Vector;

using mps::test::jitteredLattice;

std::vector<mps::Neighbour> row(mps::NeighboursInReach version, const std::vector<Vector>& x,
                                std::uint32_t i, double radius, const mps::CellList& cells)
{
    const mps::CandidateRuns runs = cells.candidateRuns(x[i]);
    std::vector<mps::Neighbour> out(runs.candidates + mps::neighboursInReachSlack);
    const mps::Neighbour* end = version(x.data(), i, radius * radius, runs, out.data());
    out.resize(static_cast<std::size_t>(end - out.data()));
    return out;
}

//- Returns the number of pairs compared.
std::size_t expectTheSameRowsIn(const std::vector<Vector>& x, double radius, int dimension)
{
    mps::CellList cells;
    cells.build(x, radius, dimension);
    std::size_t pairs = 0;
    for (std::uint32_t i = 0; i < x.size(); ++i)
    {
        const auto portable = row(mps::neighboursInReachPortable, x, i, radius, cells);
        const auto vector = row(mps::neighboursInReachAvx512, x, i, radius, cells);
        EXPECT_EQ(vector.size(), portable.size()) << "row " << i;
        for (std::size_t e = 0; e < std::min(vector.size(), portable.size()); ++e)
        {
            EXPECT_EQ(vector[e].j, portable[e].j) << "row " << i << " entry " << e;
            // The bits, not a tolerance: either version may run, and a result must not depend
            // on which.
            EXPECT_EQ(std::memcmp(&vector[e].r, &portable[e].r, sizeof(double)), 0)
                << "row " << i << " entry " << e << ": " << vector[e].r << " against "
                << portable[e].r;
        }
        pairs += portable.size();
    }
    return pairs;
}

//- Both in the order given (runs of scattered indices, whose positions the vector version
//  gathers) and in cell order, as the solver searches (runs of consecutive indices, read as
//  blocks). Returns the number of pairs compared.
std::size_t expectTheSameRows(const std::vector<Vector>& x, double radius, int dimension)
{
    mps::CellList cells;
    cells.build(x, radius, dimension);
    std::vector<Vector> inCellOrder;
    for (std::uint32_t i : cells.order())
    {
        inCellOrder.push_back(x[i]);
    }
    return expectTheSameRowsIn(x, radius, dimension) +
           expectTheSameRowsIn(inCellOrder, radius, dimension);
}

TEST(neighboursInReach, vectorVersionGivesThePortablePairsBitForBit)
{
    if (!mps::avx512Available())
    {
        GTEST_SKIP() << "this processor has no AVX-512";
    }
    const std::vector<Vector> jittered = jitteredLattice(13, 11, 9, 0.01, 0.004, 11);
    // The solver's radius: runs of about six candidates, one masked group each.
    EXPECT_GT(expectTheSameRows(jittered, 0.021, 3), 40 * jittered.size());
    // Five times the radius: runs of tens of candidates, whole groups and a partial last one.
    EXPECT_GT(expectTheSameRows(jittered, 0.05, 3), 400 * jittered.size());
    // An exact lattice at radius 2 l0: candidates at exactly the radius are left out by both.
    const std::vector<Vector> lattice = jitteredLattice(9, 8, 7, 0.01, 0.0, 12);
    EXPECT_GT(expectTheSameRows(lattice, 0.02, 3), 20 * lattice.size());
    const std::vector<Vector> plane = jitteredLattice(40, 30, 1, 0.01, 0.003, 13);
    EXPECT_GT(expectTheSameRows(plane, 0.021, 2), 16 * plane.size());
}
} // namespace
