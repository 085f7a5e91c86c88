// SPDX-License-Identifier: GPL-3.0-or-later
//- CellList::markedAround against its definition: true exactly when a particle flagged in
//  markCells is among the candidates around the position (the particles of the cells around
//  it), in 3D and 2D, at the particles and between them, with flags in one corner of the cloud so
//  that both answers occur.
#include "neighbour/CellList.hpp"

#include "JitteredLattice.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace
{
using mps::Vector;

//- Returns {positions answered true, answered false}.
std::pair<int, int> expectMarkedAroundAsDefined(const std::vector<Vector>& x, double radius,
                                                int dimension)
{
    mps::CellList cells;
    cells.build(x, radius, dimension);
    // Flagged: the particles in the corner x, y < 0.03 and one in 173 elsewhere.
    std::vector<char> flag(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        flag[i] = (x[i][0] < 0.03 && x[i][1] < 0.03) || i % 173 == 0;
    }
    cells.markCells(flag);
    int yes = 0;
    int no = 0;
    auto check = [&](const Vector& at)
    {
        bool expected = false;
        cells.forEachCandidate(at, [&](std::uint32_t j) { expected = expected || flag[j]; });
        EXPECT_EQ(cells.markedAround(at), expected) << "at " << at.transpose();
        (expected ? yes : no) += 1;
    };
    for (const Vector& xi : x)
    {
        check(xi);
        check(xi + Vector(0.004, 0.003, dimension == 3 ? 0.002 : 0.0));
    }
    return {yes, no};
}

TEST(CellList, markedAroundIsAFlaggedCandidateIn3D)
{
    const auto [yes, no] = expectMarkedAroundAsDefined(
        mps::test::jitteredLattice(17, 15, 9, 0.01, 0.004, 21), 0.021, 3);
    EXPECT_GT(yes, 200);
    EXPECT_GT(no, 200);
}

TEST(CellList, markedAroundIsAFlaggedCandidateIn2D)
{
    const auto [yes, no] = expectMarkedAroundAsDefined(
        mps::test::jitteredLattice(60, 40, 1, 0.01, 0.003, 22), 0.021, 2);
    EXPECT_GT(yes, 200);
    EXPECT_GT(no, 200);
}
} // namespace
