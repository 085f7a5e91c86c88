// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Preconditioned conjugate gradients (Saad 2003, "Iterative Methods for Sparse Linear
//  Systems", Algorithm 9.1) with a preconditioner given as a function z = M^-1 r, for
//  preconditioners that are more than a diagonal (smoothedAggregation.hpp). The stopping test
//  and the iteration count are those of conjugateGradient.hpp: |b - A x| < tolerance |b| on the
//  recursively updated residual, iterations = matrix products after the initial residual.
//  M must be symmetric positive definite and the same operator at every iteration. A
//  preconditioner found not positive (r.z <= 0 for a nonzero r) stops the solve, not converged,
//  at that iteration, with x the last iterate and the report its residual: the caller may
//  rebuild M and go on from x.
//  The sums go through parallelReduce's fixed blocks, so the iterates do not depend on the
//  thread count when M does not.
#include "pressure/PressureSolver.hpp"

#include <functional>

namespace mps
{
using Preconditioner = std::function<void(const Eigen::VectorXd& r, Eigen::VectorXd& z)>;

struct PreconditionedConjugateGradientWork
{
    Eigen::VectorXd r, z, p, q;
};

//- Solves A x = b; x holds the initial guess on entry.
SolverReport preconditionedConjugateGradient(const SparseMatrix& A, const Eigen::VectorXd& b,
                                             Eigen::VectorXd& x, double tolerance, int maxIter,
                                             const Preconditioner& precondition,
                                             PreconditionedConjugateGradientWork& work);
} // namespace mps
