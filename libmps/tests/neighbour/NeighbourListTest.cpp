// SPDX-License-Identifier: GPL-3.0-or-later
//- The cell-list search finds exactly the pairs closer than the radius that a test of every
//  pair finds, in cell order and with their distances: on a jittered cloud, on an exact lattice
//  whose points sit on cell faces and at exactly the radius, in 3D and 2D.
#include "neighbour/CellList.hpp"
#include "neighbour/NeighbourList.hpp"

#include "JitteredLattice.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace
{
using mps::Vector;

using mps::test::jitteredLattice;

//- Every row of the list against the pairs found by testing all j, in the same (index) order
//  the list uses after reordering by cell: compared as sets of j with their distances.
void expectSamePairsAsAllPairs(const std::vector<Vector>& x, double radius, int dimension)
{
    mps::CellList cells;
    cells.build(x, radius, dimension);
    // The list is built on positions in cell order, as the solver does.
    std::vector<Vector> sorted;
    for (std::uint32_t i : cells.order())
    {
        sorted.push_back(x[i]);
    }
    cells.adoptCellOrder();
    mps::NeighbourList list;
    list.build(sorted, cells, radius, std::vector<char>(sorted.size(), 1));

    std::size_t pairs = 0;
    for (std::size_t i = 0; i < sorted.size(); ++i)
    {
        std::vector<std::pair<std::uint32_t, double>> expected;
        for (std::size_t j = 0; j < sorted.size(); ++j)
        {
            const double r2 = (sorted[j] - sorted[i]).squaredNorm();
            if (j != i && r2 < radius * radius)
            {
                expected.emplace_back(static_cast<std::uint32_t>(j), std::sqrt(r2));
            }
        }
        std::vector<std::pair<std::uint32_t, double>> found;
        for (const mps::Neighbour& n : list[i])
        {
            found.emplace_back(n.j, n.r);
        }
        std::sort(found.begin(), found.end());
        ASSERT_EQ(found, expected) << "row " << i << " at " << sorted[i].transpose();
        pairs += found.size();
    }
    EXPECT_GT(pairs, 0u);
}

TEST(NeighbourList, jitteredCloudIn3dMatchesAllPairs)
{
    expectSamePairsAsAllPairs(jitteredLattice(12, 9, 10, 0.01, 0.004, 1), 0.021, 3);
}

TEST(NeighbourList, exactLatticeAtTheRadiusMatchesAllPairs)
{
    // Radius 2 l0: the cells are exactly l0 wide, so every point lies on a cell face and the
    // second neighbours along the axes sit at exactly the radius (excluded: r < radius).
    expectSamePairsAsAllPairs(jitteredLattice(9, 8, 7, 0.01, 0.0, 2), 0.02, 3);
    expectSamePairsAsAllPairs(jitteredLattice(9, 8, 7, 0.01, 0.0, 2), 0.021, 3);
}

TEST(NeighbourList, planeIn2dMatchesAllPairs)
{
    expectSamePairsAsAllPairs(jitteredLattice(30, 25, 1, 0.01, 0.003, 3), 0.021, 2);
    expectSamePairsAsAllPairs(jitteredLattice(20, 20, 1, 0.01, 0.0, 4), 0.02, 2);
}

TEST(NeighbourList, eachInteriorLatticeParticleHasTheLatticeCount)
{
    // 3D lattice at radius 2.1 l0: 6 + 12 + 8 + 6 = 32 neighbours (distances 1, sqrt 2,
    // sqrt 3, 2) for a particle two layers inside.
    const std::vector<Vector> x = jitteredLattice(7, 7, 7, 0.01, 0.0, 5);
    mps::CellList cells;
    cells.build(x, 0.021, 3);
    mps::NeighbourList list;
    list.build(x, cells, 0.021, std::vector<char>(x.size(), 1));
    const std::size_t centre = (3 * 7 + 3) * 7 + 3;
    EXPECT_EQ(list[centre].size(), 32u);
}
} // namespace

namespace
{
TEST(NeighbourList, updatingTheMovedParticlesPairsEqualsUpdatingAll)
{
    std::vector<Vector> x = jitteredLattice(8, 7, 6, 0.01, 0.003, 6);
    mps::CellList cells;
    cells.build(x, 0.021, 3);
    const std::vector<char> rows(x.size(), 1);
    mps::NeighbourList some, all;
    some.build(x, cells, 0.021, rows);
    all.build(x, cells, 0.021, rows);
    std::vector<char> moved(x.size(), 0);
    for (std::size_t i = 0; i < x.size(); i += 7)
    {
        x[i] += Vector(0.0004, -0.0003, 0.0002);
        moved[i] = 1;
    }
    some.updateDistances(x, moved);
    all.updateDistances(x);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        ASSERT_EQ(some[i].size(), all[i].size());
        for (std::size_t e = 0; e < some[i].size(); ++e)
        {
            EXPECT_EQ(some[i][e].r, all[i][e].r) << "row " << i;
        }
    }
}
} // namespace

namespace
{
TEST(NeighbourList, keptWithinASmallerRadiusIsTheListAtThatRadius)
{
    // The paper's radii: a list to 4.0 l0 kept within 2.1 l0. Each row holds the pairs of the
    // wide row that are closer than 2.1 l0, in the wide row's order and with its distances, and
    // as a set exactly those a test of every pair finds; a row the wide list left empty (no
    // row wanted) stays empty.
    const std::vector<Vector> x = jitteredLattice(14, 11, 12, 0.01, 0.003, 7);
    mps::CellList cells;
    cells.build(x, 0.04, 3);
    std::vector<char> rows(x.size(), 1);
    for (std::size_t i = 0; i < x.size(); i += 5)
    {
        rows[i] = 0;
    }
    mps::NeighbourList wide, near;
    wide.build(x, cells, 0.04, rows);
    near.keepWithin(wide, 0.021);
    ASSERT_GT(x.size(), 2 * mps::NeighbourList::rowsPerBlock); // several blocks
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        std::vector<std::pair<std::uint32_t, double>> expected, found, allPairs;
        for (const mps::Neighbour& n : wide[i])
        {
            if (n.r < 0.021)
            {
                expected.emplace_back(n.j, n.r);
            }
        }
        for (const mps::Neighbour& n : near[i])
        {
            found.emplace_back(n.j, n.r);
        }
        ASSERT_EQ(found, expected) << "row " << i; // the same order, the same bits
        for (std::size_t j = 0; rows[i] && j < x.size(); ++j)
        {
            const double r2 = (x[j] - x[i]).squaredNorm();
            if (j != i && r2 < 0.021 * 0.021)
            {
                allPairs.emplace_back(static_cast<std::uint32_t>(j), std::sqrt(r2));
            }
        }
        std::sort(found.begin(), found.end());
        ASSERT_EQ(found, allPairs) << "row " << i;
        pairs += found.size();
    }
    EXPECT_GT(pairs, 20 * x.size()); // about 30 a row inside the block
    EXPECT_EQ(near.size(), wide.size());
    EXPECT_EQ(near.radius(), 0.021);
}
} // namespace
