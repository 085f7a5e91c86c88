// SPDX-License-Identifier: GPL-3.0-or-later
//- n0 and lambda against sums written out by hand: the lattice points within re of the origin,
//  grouped by squared distance s = i^2 + j^2 (+ k^2) with the number of points on each shell.
#include "kernel/ReferenceValues.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

namespace
{
using Shells = std::vector<std::pair<int, int>>; // (s, points on the shell)

// 3D shells with s < 16 (s = 7 and 15 are not sums of three squares).
const Shells cubic = {{1, 6},   {2, 12},  {3, 8},   {4, 6},   {5, 24},  {6, 24}, {8, 12},
                      {9, 30},  {10, 24}, {11, 24}, {12, 8},  {13, 24}, {14, 48}};
// 2D shells with s < 16.
const Shells square = {{1, 4}, {2, 4}, {4, 4}, {5, 8}, {8, 4}, {9, 4}, {10, 8}, {13, 8}};

double handN0(const Shells& shells, double re)
{
    double n = 0;
    for (const auto& [s, count] : shells)
    {
        if (s < re * re)
        {
            n += count * (re / std::sqrt(double(s)) - 1);
        }
    }
    return n;
}

double handLambda(const Shells& shells, double re)
{
    double sumWr2 = 0, sumW = 0;
    for (const auto& [s, count] : shells)
    {
        if (s < re * re)
        {
            const double w = re / std::sqrt(double(s)) - 1;
            sumWr2 += count * w * s;
            sumW += count * w;
        }
    }
    return sumWr2 / sumW;
}
} // namespace

TEST(ReferenceValues, cubicLatticeRe21)
{
    // Written out: 6(2.1 - 1) + 12(2.1/sqrt2 - 1) + 8(2.1/sqrt3 - 1) + 6(2.1/2 - 1)
    const double expected = 6 * 1.1 + 12 * (2.1 / std::sqrt(2.0) - 1) +
                            8 * (2.1 / std::sqrt(3.0) - 1) + 6 * 0.05;
    EXPECT_NEAR(mps::latticeNumberDensity(3, 1.0, 2.1), expected, 1e-12);
    EXPECT_NEAR(expected, 14.4186, 1e-4);
    EXPECT_NEAR(mps::latticeLambda(3, 1.0, 2.1), handLambda(cubic, 2.1), 1e-12);
}

TEST(ReferenceValues, cubicLatticeRe40)
{
    EXPECT_NEAR(mps::latticeNumberDensity(3, 1.0, 4.0), handN0(cubic, 4.0), 1e-10);
    EXPECT_NEAR(mps::latticeLambda(3, 1.0, 4.0), handLambda(cubic, 4.0), 1e-12);
}

TEST(ReferenceValues, squareLattice)
{
    const double expected21 = 4 * 1.1 + 4 * (2.1 / std::sqrt(2.0) - 1) + 4 * 0.05;
    EXPECT_NEAR(mps::latticeNumberDensity(2, 1.0, 2.1), expected21, 1e-12);
    EXPECT_NEAR(mps::latticeNumberDensity(2, 1.0, 4.0), handN0(square, 4.0), 1e-10);
    EXPECT_NEAR(mps::latticeLambda(2, 1.0, 2.1), handLambda(square, 2.1), 1e-12);
    EXPECT_NEAR(mps::latticeLambda(2, 1.0, 4.0), handLambda(square, 4.0), 1e-12);
}

TEST(ReferenceValues, scaleWithSpacing)
{
    // n0 is dimensionless and lambda scales with l0^2.
    const double l0 = 0.0073;
    const auto values = mps::referenceValues(3, l0, 2.1 * l0, 2.1 * l0, 4.0 * l0);
    EXPECT_NEAR(values.n0, handN0(cubic, 2.1), 1e-9);
    EXPECT_NEAR(values.n0Laplacian, handN0(cubic, 4.0), 1e-9);
    EXPECT_NEAR(values.lambda / (l0 * l0), handLambda(cubic, 4.0), 1e-9);
}
