// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Linear solvers for the pressure Poisson system, chosen by `solver` in system/mpsSolution:
//    PCG      preconditioned conjugate gradients, warm-started from the last pressure;
//             preconditioner diagonal (Jacobi) | none: our parallel PCG (conjugateGradient.hpp);
//             multigrid: a smoothed-aggregation V-cycle (smoothedAggregation.hpp), whose
//             iterations do not grow with the resolution; set up anew every
//             `multigridSetupInterval` steps (default 1), its coarse levels kept in between
//             (SmoothedAggregation::remap, the unknowns followed by particle id);
//             incompleteCholesky: Eigen's, its factor rebuilt every step;
//             auto: diagonal below `autoMultigridUnknowns` unknowns (default 40,000) at the
//             first solve, else multigrid set up every 10 steps (or multigridSetupInterval)
//    cholmod  sparse Cholesky (SuiteSparse CHOLMOD), a direct solve: exact to round-off,
//             for checking the iterative solver or for small cases
//
//  Example (system/mpsSolution)
//      pressure:
//          solver: PCG
//          preconditioner: diagonal
//          tolerance: 1.0e-8     # relative residual |b - A x| / |b|
//          maxIter: 1000
//          multigridSetupInterval: 1  # steps between multigrid setups (multigrid only)
#include "dictionary/Dictionary.hpp"
#include "pressure/PressurePoissonSystem.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mps
{
struct SolverReport
{
    int iterations = 0;
    double residual = 0; // relative
    bool converged = true;
};

class PressureSolver
{
public:
    virtual ~PressureSolver() = default;
    //- x holds the initial guess on entry and the solution on exit.
    virtual SolverReport solve(const SparseMatrix& A, const Eigen::VectorXd& b,
                               Eigen::VectorXd& x) = 0;
    virtual std::string description() const = 0;
    //- Whether the solver keeps state from one step's system to the next and so wants the
    //  particle id of each unknown row (setUnknownIds) before every solve.
    virtual bool wantsUnknownIds() const { return false; }
    //- ids[k]: the particle id of unknown row k of the next solve.
    virtual void setUnknownIds(const std::vector<Label>& /*ids*/) {}
    //- What the solver did over the run beyond its iterations, for the end-of-run summary
    //  (empty: nothing to say).
    virtual std::string summary() const { return {}; }
};

const std::vector<std::string>& pressureSolverNames();

//- The solver described by dict (the `pressure` sub-dictionary of system/mpsSolution).
std::unique_ptr<PressureSolver> makePressureSolver(const Dictionary& dict);

std::unique_ptr<PressureSolver> makeConjugateGradientSolver(const Dictionary& dict);
std::unique_ptr<PressureSolver> makeCholmodSolver(const Dictionary& dict);
} // namespace mps
