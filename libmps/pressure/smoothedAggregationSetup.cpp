// SPDX-License-Identifier: GPL-3.0-or-later
//- The hierarchy of SmoothedAggregation (smoothedAggregation.hpp, setup steps 1-4): per level the
//  inverse diagonal, the eigenvalue estimate the smoother needs, the aggregates, the smoothed
//  prolongator and the Galerkin coarse matrix; the V-cycle is in smoothedAggregationCycle.cpp,
//  keeping a hierarchy for the next matrix in smoothedAggregationReuse.cpp.
#include "pressure/smoothedAggregation.hpp"

#include "core/Parallel.hpp"
#include "pressure/pairedRowTimes.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace mps
{
namespace
{
Eigen::VectorXd inverseDiagonalOf(const SparseMatrix& A)
{
    Eigen::VectorXd inverse(A.rows());
    parallelFor(static_cast<std::size_t>(A.rows()), [&](std::size_t k)
    {
        const double d = A.coeff(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(k));
        inverse[static_cast<Eigen::Index>(k)] = d != 0 ? 1 / d : 1.0;
    });
    return inverse;
}

//- Largest eigenvalue of D^-1 A by the Lanczos method (Saad 2003, Algorithm 6.15) in the inner
//  product (x, y)_D = x.D y, in which D^-1 A is self-adjoint, from a fixed vector so that the
//  estimate does not depend on the threads. Lanczos, not power iteration: twelve power
//  iterations put the L/20 estimate 17 % below the value (1.08 against 1.30), and a Chebyshev
//  smoother whose interval stops short of the spectrum amplifies the modes beyond it (the cycle
//  diverged). Lanczos comes within about 1 % from below in 12 steps, which the smoother's
//  factor 1.1 covers.
double largestEigenvalue(const SparseMatrix& A, const Eigen::VectorXd& inverseDiagonal)
{
    const std::size_t n = static_cast<std::size_t>(A.rows());
    const int steps = static_cast<int>(std::min<std::size_t>(12, n));
    Eigen::VectorXd v(A.rows()), vOld = Eigen::VectorXd::Zero(A.rows()), w(A.rows());
    for (std::size_t k = 0; k < n; ++k)
    {
        // A fixed, rough vector: it has components along every eigenvector.
        v[static_cast<Eigen::Index>(k)] = std::sin(12.9898 * static_cast<double>(k) + 1.0);
    }
    const auto dotD = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& c)
    { return parallelSum(n, [&](std::size_t k) { return a[k] * c[k] / inverseDiagonal[k]; }); };
    v /= std::sqrt(dotD(v, v));
    Eigen::VectorXd alpha = Eigen::VectorXd::Zero(steps), beta = Eigen::VectorXd::Zero(steps);
    int done = 0;
    for (int j = 0; j < steps; ++j)
    {
        const double betaOld = j > 0 ? beta[j - 1] : 0.0;
        parallelFor(n, [&](std::size_t k)
        {
            const auto i = static_cast<Eigen::Index>(k);
            w[i] = inverseDiagonal[i] * pairedRowTimes(A, i, v.data()) - betaOld * vOld[i];
        });
        alpha[j] = dotD(w, v);
        w -= alpha[j] * v;
        done = j + 1;
        const double norm = std::sqrt(std::max(dotD(w, w), 0.0));
        if (j + 1 == steps || norm < 1e-12 * std::abs(alpha[j]))
        {
            break;
        }
        beta[j] = norm;
        vOld.swap(v);
        v = w / norm;
    }
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(done, done);
    for (int j = 0; j < done; ++j)
    {
        T(j, j) = alpha[j];
        if (j + 1 < done)
        {
            T(j, j + 1) = T(j + 1, j) = beta[j];
        }
    }
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(T, Eigen::EigenvaluesOnly)
        .eigenvalues()
        .maxCoeff();
}

//- A compressed-row matrix of rows x columns whose row i is what row(i, add) adds up, with
//  add(column, value) summing into a dense accumulator (Gustavson 1978). Rows are independent,
//  and each row's sums run in the order row(i) adds them, so the result does not depend on the
//  threads; the rows are split into a few blocks per thread, each with its own accumulator.
template<class Row>
SparseMatrix assembleRows(Eigen::Index rows, Eigen::Index columns, Row&& row)
{
    const std::size_t blocks = static_cast<std::size_t>(4 * threadCount());
    const Eigen::Index perBlock = (rows + static_cast<Eigen::Index>(blocks) - 1) /
                                  static_cast<Eigen::Index>(blocks);
    std::vector<std::vector<int>> blockColumn(blocks);
    std::vector<std::vector<double>> blockValue(blocks);
    SparseMatrix M(rows, columns);
    int* outer = M.outerIndexPtr();
    parallelFor(blocks, [&](std::size_t b)
    {
        std::vector<double> sum(static_cast<std::size_t>(columns), 0.0);
        std::vector<char> touched(static_cast<std::size_t>(columns), 0);
        std::vector<int> list;
        // Local vectors, moved into place at the end: the headers in blockColumn and
        // blockValue share cache lines, and push_back on them from two threads at once is
        // false sharing (it was in the neighbour list: 50 % more processor time).
        std::vector<int> column;
        std::vector<double> value;
        const Eigen::Index begin = std::min(rows, static_cast<Eigen::Index>(b) * perBlock);
        const Eigen::Index end = std::min(rows, begin + perBlock);
        column.reserve(static_cast<std::size_t>(end - begin) * 32);
        value.reserve(static_cast<std::size_t>(end - begin) * 32);
        for (Eigen::Index i = begin; i < end; ++i)
        {
            list.clear();
            row(i, [&](int c, double v)
            {
                if (!touched[c])
                {
                    touched[c] = 1;
                    list.push_back(c);
                }
                sum[c] += v;
            });
            std::sort(list.begin(), list.end());
            for (const int c : list)
            {
                column.push_back(c);
                value.push_back(sum[c]);
                sum[c] = 0;
                touched[c] = 0;
            }
            outer[i + 1] = static_cast<int>(list.size());
        }
        blockColumn[b] = std::move(column);
        blockValue[b] = std::move(value);
    });
    outer[0] = 0;
    for (Eigen::Index i = 0; i < rows; ++i)
    {
        outer[i + 1] += outer[i];
    }
    M.resizeNonZeros(outer[rows]);
    parallelFor(blocks, [&](std::size_t b)
    {
        const Eigen::Index begin = std::min(rows, static_cast<Eigen::Index>(b) * perBlock);
        std::copy(blockColumn[b].begin(), blockColumn[b].end(), M.innerIndexPtr() + outer[begin]);
        std::copy(blockValue[b].begin(), blockValue[b].end(), M.valuePtr() + outer[begin]);
    });
    return M;
}

//- P^T by a counting sort of P's entries by column (serial: one pass over the entries).
SparseMatrix transposed(const SparseMatrix& P)
{
    SparseMatrix R(P.cols(), P.rows());
    int* outer = R.outerIndexPtr();
    std::fill(outer, outer + P.cols() + 1, 0);
    for (int e = 0; e < P.nonZeros(); ++e)
    {
        ++outer[P.innerIndexPtr()[e] + 1];
    }
    for (Eigen::Index c = 0; c < P.cols(); ++c)
    {
        outer[c + 1] += outer[c];
    }
    R.resizeNonZeros(P.nonZeros());
    std::vector<int> next(outer, outer + P.cols());
    for (Eigen::Index i = 0; i < P.rows(); ++i)
    {
        for (int e = P.outerIndexPtr()[i]; e < P.outerIndexPtr()[i + 1]; ++e)
        {
            const int slot = next[P.innerIndexPtr()[e]]++;
            R.innerIndexPtr()[slot] = static_cast<int>(i);
            R.valuePtr()[slot] = P.valuePtr()[e];
        }
    }
    return R;
}

//- Aggregates of the strong-connection graph (Vanek, Mandel & Brezina 1996, section 4):
//  pass 1 makes an aggregate of every row whose strong neighbours are all still free, with
//  those neighbours; pass 2 joins each row left over to the aggregate of pass 1 it is most
//  strongly connected to; pass 3 groups what is still free with its free strong neighbours.
//  A row with no strong coupling (a PPE row whose neighbours are all Dirichlet) is in no
//  aggregate (-1): the smoother treats it alone, and it does not pile up as a singleton on every
//  coarse level.
std::vector<int> aggregates(const SparseMatrix& A, const Eigen::VectorXd& inverseDiagonal,
                            double theta, int& count)
{
    const Eigen::Index n = A.rows();
    const int* outer = A.outerIndexPtr();
    const int* column = A.innerIndexPtr();
    const double* value = A.valuePtr();
    // strong(e): entry e of row i couples i to another row strongly. theta^2 a_ii a_jj < a_ij^2.
    std::vector<char> strong(static_cast<std::size_t>(A.nonZeros()));
    parallelFor(static_cast<std::size_t>(n), [&](std::size_t i)
    {
        for (int e = outer[i]; e < outer[i + 1]; ++e)
        {
            const int j = column[e];
            strong[e] = j != static_cast<int>(i) &&
                        value[e] * value[e] * inverseDiagonal[static_cast<Eigen::Index>(i)] *
                                inverseDiagonal[j] > theta * theta;
        }
    });
    std::vector<int> aggregate(static_cast<std::size_t>(n), -1);
    count = 0;
    for (Eigen::Index i = 0; i < n; ++i)
    {
        if (aggregate[i] >= 0)
        {
            continue;
        }
        bool free = true, connected = false;
        for (int e = outer[i]; e < outer[i + 1] && free; ++e)
        {
            connected |= strong[e] != 0;
            free = !strong[e] || aggregate[column[e]] < 0;
        }
        if (free && connected)
        {
            aggregate[i] = count;
            for (int e = outer[i]; e < outer[i + 1]; ++e)
            {
                if (strong[e])
                {
                    aggregate[column[e]] = count;
                }
            }
            ++count;
        }
    }
    const std::vector<int> firstPass = aggregate;
    for (Eigen::Index i = 0; i < n; ++i)
    {
        if (aggregate[i] >= 0)
        {
            continue;
        }
        double strongest = 0;
        for (int e = outer[i]; e < outer[i + 1]; ++e)
        {
            if (strong[e] && firstPass[column[e]] >= 0 && std::abs(value[e]) > strongest)
            {
                strongest = std::abs(value[e]);
                aggregate[i] = firstPass[column[e]];
            }
        }
    }
    for (Eigen::Index i = 0; i < n; ++i)
    {
        bool connected = false;
        for (int e = outer[i]; e < outer[i + 1]; ++e)
        {
            connected |= strong[e] != 0;
        }
        if (aggregate[i] >= 0 || !connected)
        {
            continue; // a row coupled to no other stays out of the coarse levels (aggregate -1)
        }
        aggregate[i] = count;
        for (int e = outer[i]; e < outer[i + 1]; ++e)
        {
            if (strong[e] && aggregate[column[e]] < 0)
            {
                aggregate[column[e]] = count;
            }
        }
        ++count;
    }
    return aggregate;
}

//- Smoothed prolongator P = (I - omega D^-1 A) P_tent, where P_tent(i, aggregate(i)) = 1:
//  row i of P sums the row of (I - omega D^-1 A) over each aggregate its entries fall in.
SparseMatrix smoothedProlongator(const SparseMatrix& A, const Eigen::VectorXd& inverseDiagonal,
                                 double omega, const std::vector<int>& aggregate, int coarseRows)
{
    return assembleRows(A.rows(), coarseRows, [&](Eigen::Index i, auto&& add)
    {
        const double scale = omega * inverseDiagonal[i];
        for (int e = A.outerIndexPtr()[i]; e < A.outerIndexPtr()[i + 1]; ++e)
        {
            const int j = A.innerIndexPtr()[e];
            if (aggregate[j] >= 0)
            {
                add(aggregate[j], (j == i ? 1.0 : 0.0) - scale * A.valuePtr()[e]);
            }
        }
    });
}

//- Row i of L times R, both compressed rows.
SparseMatrix product(const SparseMatrix& L, const SparseMatrix& R)
{
    return assembleRows(L.rows(), R.cols(), [&](Eigen::Index i, auto&& add)
    {
        for (int e = L.outerIndexPtr()[i]; e < L.outerIndexPtr()[i + 1]; ++e)
        {
            const int k = L.innerIndexPtr()[e];
            const double a = L.valuePtr()[e];
            for (int f = R.outerIndexPtr()[k]; f < R.outerIndexPtr()[k + 1]; ++f)
            {
                add(R.innerIndexPtr()[f], a * R.valuePtr()[f]);
            }
        }
    });
}
} // namespace

void SmoothedAggregation::setup(const SparseMatrix& A)
{
    levels_.clear();
    levels_.reserve(static_cast<std::size_t>(options_.maxLevels)); // keeps the pointers valid
    levels_.emplace_back();
    levels_[0].A = &A; // the finest level is the caller's matrix, not a copy
    while (true)
    {
        Level& level = levels_.back();
        fitSmoother(level);
        const Eigen::Index n = level.A->rows();
        level.b.resize(n);
        level.x.resize(n);
        level.r.resize(n);
        level.d.resize(n);
        if (n <= options_.coarseSize || static_cast<int>(levels_.size()) == options_.maxLevels)
        {
            break;
        }
        int coarseRows = 0;
        const std::vector<int> aggregate =
            aggregates(*level.A, level.inverseDiagonal, options_.strengthThreshold, coarseRows);
        if (coarseRows >= n)
        {
            break; // no coarsening: nothing is strongly connected
        }
        SparseMatrix P = smoothedProlongator(*level.A, level.inverseDiagonal,
                                             4.0 / (3.0 * level.rho), aggregate, coarseRows);
        SparseMatrix R = transposed(P);
        SparseMatrix coarse = product(R, product(*level.A, P));
        level.P = std::move(P);
        level.R = std::move(R);
        levels_.emplace_back();
        levels_.back().coarseA = std::move(coarse);
        levels_.back().A = &levels_.back().coarseA;
    }
    // A dense factor only of a small level: if the coarsening stalled (maxLevels, or a level
    // that would not aggregate), the last level is smoothed instead, which keeps the cycle
    // symmetric positive definite (a Chebyshev polynomial from zero is positive on the spectrum).
    // coarseFactor_ is not reset when unused: assigning a default-constructed Eigen::LLT copies
    // its uninitialised ComputationInfo (UndefinedBehaviorSanitizer: invalid enum load).
    const bool direct = levels_.back().A->rows() <= 4 * options_.coarseSize;
    if (direct)
    {
        coarseFactor_.compute(Eigen::MatrixXd(*levels_.back().A));
    }
    directCoarse_ = direct;
}

void SmoothedAggregation::fitSmoother(Level& level, bool keepSpectralRadius)
{
    level.inverseDiagonal = inverseDiagonalOf(*level.A);
    if (!keepSpectralRadius || level.rho <= 0)
    {
        level.rho = largestEigenvalue(*level.A, level.inverseDiagonal);
    }
}

SparseMatrix SmoothedAggregation::transpose(const SparseMatrix& P)
{
    return transposed(P);
}

double SmoothedAggregation::operatorComplexity() const
{
    double total = 0;
    for (const Level& level : levels_)
    {
        total += static_cast<double>(level.A->nonZeros());
    }
    return total / static_cast<double>(levels_[0].A->nonZeros());
}
} // namespace mps
