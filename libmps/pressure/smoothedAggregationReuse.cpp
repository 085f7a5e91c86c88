// SPDX-License-Identifier: GPL-3.0-or-later
//- Keeping a hierarchy of SmoothedAggregation (smoothedAggregation.hpp) for the next matrix:
//  refresh (the same unknowns) and remap (the unknowns renumbered, some new), which fit the
//  finest level's smoother to the new matrix and keep the coarse levels of the last setup.
#include "pressure/smoothedAggregation.hpp"

#include <cmath>

namespace mps
{
void SmoothedAggregation::refresh(const SparseMatrix& A)
{
    if (levels_.empty() || levels_.front().A->rows() != A.rows())
    {
        setup(A);
        return;
    }
    Level& finest = levels_.front();
    finest.A = &A;
    fitSmoother(finest);
    if (levels_.size() == 1 && directCoarse_)
    {
        coarseFactor_.compute(Eigen::MatrixXd(A));
    }
}

void SmoothedAggregation::remap(const SparseMatrix& A, const std::vector<int>& oldRowOf)
{
    if (levels_.size() < 2)
    {
        setup(A); // one level: nothing coarse to keep
        return;
    }
    Level& finest = levels_.front();
    const SparseMatrix& old = finest.P;
    SparseMatrix P(A.rows(), old.cols());
    P.reserve(old.nonZeros());
    for (Eigen::Index k = 0; k < A.rows(); ++k)
    {
        P.startVec(k);
        int o = oldRowOf[static_cast<std::size_t>(k)];
        const bool isNew = o < 0;
        // A new unknown joins the aggregates of its most strongly coupled kept neighbour, as a
        // leftover row joins a neighbouring aggregate in the setup. With an empty row the
        // coarse levels would not see it: a tenth of the unknowns new took 54 iterations
        // against a fresh setup's 18, 1 % 26; with the neighbour's row 18 and 18
        // (SmoothedAggregationTest, 2026-12-15).
        double strongest = 0;
        for (SparseMatrix::InnerIterator it(A, k); isNew && it; ++it)
        {
            const int j = oldRowOf[static_cast<std::size_t>(it.col())];
            if (it.col() != k && j >= 0 && std::abs(it.value()) > strongest)
            {
                strongest = std::abs(it.value());
                o = j;
            }
        }
        if (o < 0)
        {
            continue; // no kept neighbour: the smoother alone acts on it
        }
        for (SparseMatrix::InnerIterator it(old, o); it; ++it)
        {
            P.insertBack(k, it.col()) = it.value();
        }
    }
    P.finalize();
    finest.R = transpose(P);
    finest.P = std::move(P);
    const Eigen::Index n = A.rows();
    finest.b.resize(n);
    finest.x.resize(n);
    finest.r.resize(n);
    finest.d.resize(n);
    finest.A = &A;
    fitSmoother(finest, true); // the last setup's estimate (remap's comment)
}
} // namespace mps
