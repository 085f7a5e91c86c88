// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/preconditionedConjugateGradient.hpp"

#include "core/Parallel.hpp"
#include "pressure/sparseRowTimes.hpp"
#include "pressure/stoppingTest.hpp"

#include <cmath>

namespace mps
{
namespace
{
constexpr std::size_t rowsPerBlock = 1024; // as conjugateGradient.cpp, for the same reasons

constexpr auto plus = [](double a, double c) { return a + c; };
} // namespace

SolverReport preconditionedConjugateGradient(const SparseMatrix& A, const Eigen::VectorXd& b,
                                             Eigen::VectorXd& x, double tolerance, int maxIter,
                                             const Preconditioner& precondition,
                                             PreconditionedConjugateGradientWork& w)
{
    const std::size_t m = static_cast<std::size_t>(b.size());
    w.r.resize(b.size());
    w.z.resize(b.size());
    w.p.resize(b.size());
    w.q.resize(b.size());
    const StoppingTest stop = stoppingTest(b, tolerance);
    if (stop.bNorm2 == 0)
    {
        x.setZero();
        return {};
    }
    double rr = parallelReduce(m, rowsPerBlock, 0.0, [&](std::size_t k)
    {
        w.r[k] = b[k] - sparseRowTimes(A, k, x.data());
        return w.r[k] * w.r[k];
    }, plus);
    int iteration = 0;
    if (rr < stop.threshold)
    {
        return {0, std::sqrt(rr / stop.bNorm2), true};
    }
    precondition(w.r, w.z);
    double rz = parallelReduce(m, rowsPerBlock, 0.0, [&](std::size_t k)
    {
        w.p[k] = w.z[k];
        return w.r[k] * w.z[k];
    }, plus);
    // !(rz > 0) also catches a NaN from the preconditioner.
    while (iteration < maxIter && rz > 0)
    {
        const double pq = parallelReduce(m, rowsPerBlock, 0.0, [&](std::size_t k)
        {
            w.q[k] = sparseRowTimes(A, k, w.p.data());
            return w.p[k] * w.q[k];
        }, plus);
        const double alpha = rz / pq;
        rr = parallelReduce(m, rowsPerBlock, 0.0, [&](std::size_t k)
        {
            x[k] += alpha * w.p[k];
            w.r[k] -= alpha * w.q[k];
            return w.r[k] * w.r[k];
        }, plus);
        ++iteration;
        if (rr < stop.threshold)
        {
            break;
        }
        precondition(w.r, w.z);
        const double rzNew = parallelReduce(m, rowsPerBlock, 0.0,
                                            [&](std::size_t k) { return w.r[k] * w.z[k]; }, plus);
        if (!(rzNew > 0))
        {
            break; // M is not positive on r: a CG step with it would not reduce the error
        }
        const double beta = rzNew / rz;
        rz = rzNew;
        parallelFor(m, [&](std::size_t k) { w.p[k] = w.z[k] + beta * w.p[k]; });
    }
    return {iteration, std::sqrt(rr / stop.bNorm2), rr < stop.threshold};
}
} // namespace mps
