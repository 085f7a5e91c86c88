// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Smoothed-aggregation algebraic multigrid (Vanek, Mandel & Brezina 1996, "Algebraic multigrid
//  by smoothed aggregation for second and fourth order elliptic problems", Computing 56) as a
//  preconditioner for conjugate gradients on the PPE. Jacobi-preconditioned CG needs iterations
//  that grow like 1/l0 (99 at L/20, 285 at L/60 on the first steps of damBreak); a multigrid
//  V-cycle removes the smooth error on coarse levels, so its iteration count hardly grows.
//
//  Setup, per level, from the matrix A (symmetric, positive definite, an M-matrix for the PPE):
//    1. strength: j is strongly connected to i if |a_ij| > theta sqrt(a_ii a_jj). The PPE's
//       couplings are all weak by the usual theta = 0.08: at re = 2.1 l0 the nearest
//       neighbour's is 0.076 sqrt(a_ii a_jj) (w = 1.1 of n0 = 14.4), so theta 0.08 left the
//       rows almost unaggregated (16,806 -> 12,443 at L/20). theta = 0 takes every neighbour;
//       0.02 and 0.05 (the nearest 18 or 6) gave no fewer iterations at more setup
//       (ppeBenchmark -theta -degree 2, L/20: 14 / 14 / 13 iterations, setup 45 / 79 / 88 ms);
//    2. aggregates of strongly connected rows (Vanek et al. 1996, section 4: a root and its
//       whole neighbourhood, then leftovers joined to a neighbouring aggregate);
//    3. tentative prolongator: 1 in row i, column aggregate(i) (the constant null space of the
//       Laplacian), smoothed once by damped Jacobi: P = (I - omega D^-1 A) P_tent, with
//       omega = 4 / (3 rho(D^-1 A)) (rho by power iteration);
//    4. Galerkin coarse matrix A_c = P^T A P, until a level has at most coarseSize rows, which
//       are solved exactly by a dense Cholesky factor (a larger last level, if the coarsening
//       stalls, is smoothed instead).
//  The cycle is a V-cycle from a zero guess with a Chebyshev smoother in D^-1 A (Adams, Brezina,
//  Hu & Tuminaro 2003) of the same degree before and after the coarse correction: a polynomial
//  in A is symmetric, and the same one before and after keeps the V-cycle symmetric positive
//  definite, which CG requires of a preconditioner (a Gauss-Seidel sweep forward would not).
//
//  Every product and smoothing sweep runs in parallel over rows with no reductions, so the
//  preconditioner does not depend on the thread count (the setup is serial where it must be:
//  the aggregation is a greedy pass over the rows in order).
#include "pressure/PressurePoissonSystem.hpp"

#include <Eigen/Dense>

#include <vector>

namespace mps
{
struct SmoothedAggregationOptions
{
    double strengthThreshold = 0.0;  // theta of the aggregation (see above)
    int smootherDegree = 1;          // Chebyshev degree, before and after. Degree 2 took
                                     // 14 iterations at L/20 and L/45 against 12 and 18, but
                                     // its solve cost 1.7 and 1.15 times as much CPU
                                     // (ppeBenchmark -cpu -degree, 2026-12-15); degree 1 is
                                     // Jacobi damped by 2 / (lambdaMax + lambdaMax / 30)
    double eigenRatio = 30;          // the smoother damps [hi / eigenRatio, hi], hi = 1.1 rho
    int coarseSize = 400;            // rows of the level solved directly
    int maxLevels = 10;
};

class SmoothedAggregation
{
public:
    explicit SmoothedAggregation(SmoothedAggregationOptions options = {}) : options_(options) {}

    //- Builds the hierarchy of A. A must outlive the apply calls (it is not copied).
    void setup(const SparseMatrix& A);

    //- Keeps the coarse levels (aggregates, prolongators, coarse matrices) of the last setup and
    //  takes A, of the same size, as the finest level: its diagonal and eigenvalue estimate are
    //  recomputed, so the smoother fits A, while the coarse correction is that of the old matrix.
    //  The cycle stays symmetric positive definite; it is a weaker preconditioner the more A
    //  differs from the matrix of the setup (ppeBenchmark -reuse measures by how much).
    void refresh(const SparseMatrix& A);

    //- refresh for a matrix whose unknowns are renumbered, some dropped and some new: row k of
    //  A is row oldRowOf[k] of the last setup's matrix, or new (-1). The finest prolongator's
    //  rows follow their unknowns; a new unknown takes the row of its most strongly coupled
    //  kept neighbour (none: an empty row, the smoother alone acts on it). Any prolongator
    //  keeps the cycle symmetric positive definite. The solver keeps a hierarchy for a few
    //  steps this way (`multigridSetupInterval`, PressureSolver.hpp).
    //  The finest level's smoother keeps the eigenvalue estimate of the last setup (its 12
    //  Lanczos products are about a tenth of a step at L/60) and takes only the new diagonal. The degree-1 smoother then damps only while rho(D^-1 A) of the new
    //  matrix stays below 1.137 times that estimate (omega = 2 / (1.1 rho (1 + 1/30))); beyond
    //  it the cycle may stop being positive, which the caller must watch for (the CG stops,
    //  preconditionedConjugateGradient.hpp).
    void remap(const SparseMatrix& A, const std::vector<int>& oldRowOf);

    //- z = M^-1 r: one V-cycle from z = 0.
    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z);

    int levels() const { return static_cast<int>(levels_.size()); }
    //- Rows and nonzeros of level l.
    long rows(int l) const { return levels_[l].A->rows(); }
    long nonZeros(int l) const { return levels_[l].A->nonZeros(); }
    //- The estimate of the spectral radius of D^-1 A on level l that the smoother uses.
    double spectralRadius(int l) const { return levels_[l].rho; }
    //- Sum of the nonzeros of all levels over those of the finest.
    double operatorComplexity() const;

private:
    struct Level
    {
        const SparseMatrix* A = nullptr; // the caller's matrix on the finest level, else coarseA
        SparseMatrix coarseA, P, R;      // R = P^T, stored so that restriction is a row loop too
        Eigen::VectorXd inverseDiagonal;
        double rho = 0;               // spectral radius estimate of D^-1 A
        Eigen::VectorXd b, x, r, d;   // work vectors of the cycle
    };

    //- The inverse diagonal and (unless keepSpectralRadius) the eigenvalue estimate of
    //  level.A, which the smoother uses.
    static void fitSmoother(Level& level, bool keepSpectralRadius = false);
    static SparseMatrix transpose(const SparseMatrix& P);
    void smooth(Level& level, bool zeroGuess);
    void cycle(std::size_t l);

    SmoothedAggregationOptions options_;
    std::vector<Level> levels_;
    Eigen::LLT<Eigen::MatrixXd> coarseFactor_;
    bool directCoarse_ = true; // the coarsest level is solved by coarseFactor_, else smoothed
};
} // namespace mps
