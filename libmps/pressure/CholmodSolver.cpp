// SPDX-License-Identifier: GPL-3.0-or-later
//- Direct sparse Cholesky through Eigen's CHOLMOD wrapper. The particles move, so the pattern
//  changes each step and the symbolic analysis is redone with each factorisation.
#include "core/Log.hpp"
#include "pressure/PressureSolver.hpp"

#include <Eigen/CholmodSupport>

namespace mps
{
namespace
{
class CholmodSolver : public PressureSolver
{
public:
    SolverReport solve(const SparseMatrix& A, const Eigen::VectorXd& b,
                       Eigen::VectorXd& x) override
    {
        if (A.rows() == 0)
        {
            return {};
        }
        columnMajor_ = A; // A is symmetric: the same matrix in CHOLMOD's column-major form
        solver_.compute(columnMajor_);
        if (solver_.info() != Eigen::Success)
        {
            return {1, 1.0, false};
        }
        x = solver_.solve(b);
        const double bNorm = b.norm();
        const double residual = bNorm > 0 ? (b - A * x).norm() / bNorm : 0.0;
        return {1, residual, solver_.info() == Eigen::Success};
    }

    std::string description() const override { return "cholmod (direct sparse Cholesky)"; }

private:
    Eigen::SparseMatrix<double, Eigen::ColMajor, int> columnMajor_;
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double, Eigen::ColMajor, int>, Eigen::Lower>
        solver_;
};
} // namespace

std::unique_ptr<PressureSolver> makeCholmodSolver(const Dictionary& dict)
{
    // The iterative solver's settings may stay in the dictionary when switching to cholmod.
    for (const char* key : {"preconditioner", "tolerance", "maxIter"})
    {
        dict.found(key);
    }
    return std::make_unique<CholmodSolver>();
}
} // namespace mps
