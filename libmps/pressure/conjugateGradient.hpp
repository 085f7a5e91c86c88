// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Preconditioned conjugate gradients (Hestenes & Stiefel 1952; Saad 2003, "Iterative Methods
//  for Sparse Linear Systems", Algorithm 9.1) with the Jacobi (diagonal) preconditioner, on
//  the compressed-row PPE matrix. The method is Eigen's ConjugateGradient with the same
//  stopping test, |b - A x| < tolerance |b| on the recursively updated residual, written here
//  so that every vector operation runs in parallel, not only the matrix product: at L/20 the
//  serial dot products and updates kept two threads from being much faster than one.
//
//  Each iteration makes three passes over the vectors, with the work that can share a pass
//  fused into it:
//    1. q = A p, together with p.q                  (alpha = r.z / p.q)
//    2. x += alpha p, r -= alpha q, with r.z and r.r (z = D^-1 r is not stored)
//    3. p = D^-1 r + beta p                         (beta = r.z new / r.z old)
//  The sums go through parallelReduce's fixed blocks, so the iterates are bitwise the same
//  whatever the thread count.
#include "pressure/PressureSolver.hpp"

namespace mps
{
//- Work vectors of the iteration, kept by the caller so that a time step allocates nothing.
struct ConjugateGradientWork
{
    Eigen::VectorXd inverseDiagonal, r, p, q;
};

//- Solves A x = b; x holds the initial guess on entry. jacobi false: no preconditioner.
//  iterations counts the matrix products after the initial residual.
SolverReport conjugateGradient(const SparseMatrix& A, const Eigen::VectorXd& b,
                               Eigen::VectorXd& x, double tolerance, int maxIter, bool jacobi,
                               ConjugateGradientWork& work);
} // namespace mps
