// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/conjugateGradient.hpp"

#include "core/Parallel.hpp"
#include "pressure/sparseRowTimes.hpp"
#include "pressure/stoppingTest.hpp"

#include <cmath>

namespace mps
{
namespace
{
//- Rows per reduction block: small enough that two threads get nearly equal shares of the
//  ~17,000 rows of the L/20 case, large enough that a block's loop dominates its overhead.
constexpr std::size_t rowsPerBlock = 1024;

//- Sets r = b - A x and p = D^-1 r; returns (r.r, r.D^-1 r).
PairSum initialResidual(const SparseMatrix& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x,
                        ConjugateGradientWork& w)
{
    return parallelReduce(static_cast<std::size_t>(b.size()), rowsPerBlock, PairSum{},
                          [&](std::size_t k)
    {
        const double r = b[k] - sparseRowTimes(A, k, x.data());
        w.r[k] = r;
        w.p[k] = w.inverseDiagonal[k] * r;
        return PairSum{r * r, r * w.p[k]};
    }, addPairSums, Schedule::fixed);
}
} // namespace

SolverReport conjugateGradient(const SparseMatrix& A, const Eigen::VectorXd& b,
                               Eigen::VectorXd& x, double tolerance, int maxIter, bool jacobi,
                               ConjugateGradientWork& w)
{
    const std::size_t m = static_cast<std::size_t>(b.size());
    w.inverseDiagonal.resize(b.size());
    w.r.resize(b.size());
    w.p.resize(b.size());
    w.q.resize(b.size());
    // Eigen's DiagonalPreconditioner: 1 / A_kk, or 1 where the diagonal is zero.
    parallelFor(m, [&](std::size_t k)
    {
        const double d = jacobi ? A.coeff(k, k) : 1.0;
        w.inverseDiagonal[k] = d != 0 ? 1 / d : 1.0;
    });
    const StoppingTest stop = stoppingTest(b, tolerance);
    if (stop.bNorm2 == 0)
    {
        x.setZero();
        return {};
    }

    const PairSum initial = initialResidual(A, b, x, w);
    double rr = initial.first;
    int iteration = 0;
    // The iterations in one parallel region: three barriers an iteration instead of three
    // thread starts and joins (parallelTeam). Each thread keeps its own copy of the scalars;
    // they are the same bits on every thread.
    parallelTeam((m + rowsPerBlock - 1) / rowsPerBlock, [&](TeamMember& team)
    {
        double rrHere = initial.first;
        double rz = initial.second;
        int done = 0;
        while (rrHere >= stop.threshold && done < maxIter)
        {
            const double pq = team.sum(m, rowsPerBlock, [&](std::size_t k)
            {
                w.q[k] = sparseRowTimes(A, k, w.p.data());
                return PairSum{w.p[k] * w.q[k], 0.0};
            }).first;
            const double alpha = rz / pq;
            const PairSum sums = team.sum(m, rowsPerBlock, [&](std::size_t k)
            {
                x[k] += alpha * w.p[k];
                const double r = w.r[k] - alpha * w.q[k];
                w.r[k] = r;
                return PairSum{r * r, r * r * w.inverseDiagonal[k]};
            });
            ++done;
            rrHere = sums.first;
            if (rrHere < stop.threshold)
            {
                break;
            }
            const double beta = sums.second / rz;
            rz = sums.second;
            team.forEach(m, [&](std::size_t k)
                         { w.p[k] = w.inverseDiagonal[k] * w.r[k] + beta * w.p[k]; });
        }
        if (team.first())
        {
            rr = rrHere;
            iteration = done;
        }
    });
    return {iteration, std::sqrt(rr / stop.bNorm2), rr < stop.threshold};
}
} // namespace mps
