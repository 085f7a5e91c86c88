// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Private to libmps/pressure: one row of a multigrid matrix (a level's A, P or R) times a
//  vector, shared by the hierarchy setup (smoothedAggregationSetup.cpp, the Lanczos estimate)
//  and the cycle (smoothedAggregationCycle.cpp).
#include "pressure/PressurePoissonSystem.hpp"

namespace mps
{
//- Row k of M times v in two partial sums, of the even and of the odd entries of the row. The
//  order is fixed, so the result does not depend on the thread count. It is not sparseRowTimes
//  (sparseRowTimes.hpp, the conjugate-gradient product): that one adds in four partial sums, a
//  different order and so other bits (with it here, damBreak at L/20 with multigrid writes
//  another 0.02/particles.vtu), and the multigrid's results are kept as they are.
inline double pairedRowTimes(const SparseMatrix& M, Eigen::Index k, const double* v)
{
    const int* column = M.innerIndexPtr();
    const double* value = M.valuePtr();
    double s0 = 0, s1 = 0;
    int e = M.outerIndexPtr()[k];
    const int end = M.outerIndexPtr()[k + 1];
    for (; e + 1 < end; e += 2)
    {
        s0 += value[e] * v[column[e]];
        s1 += value[e + 1] * v[column[e + 1]];
    }
    if (e < end)
    {
        s0 += value[e] * v[column[e]];
    }
    return s0 + s1;
}
} // namespace mps
