// SPDX-License-Identifier: GPL-3.0-or-later
//- Preconditioned conjugate gradients: our own parallel PCG (conjugateGradient.hpp) for the
//  diagonal preconditioner and for none; the same method with a smoothed-aggregation multigrid
//  V-cycle (preconditionedConjugateGradient.hpp, smoothedAggregation.hpp); Eigen's ConjugateGradient with its incomplete Cholesky
//  factor, whose matrix-vector product Eigen runs in parallel with OpenMP.
#include "core/Log.hpp"
#include "pressure/PressureSolver.hpp"
#include "pressure/conjugateGradient.hpp"
#include "pressure/preconditionedConjugateGradient.hpp"
#include "pressure/smoothedAggregation.hpp"

#include <Eigen/IterativeLinearSolvers>

#include <algorithm>

namespace mps
{
namespace
{
std::string describe(const std::string& preconditioner, double tolerance, int maxIter)
{
    return format("PCG (%s preconditioner, tolerance %g, maxIter %d)", preconditioner.c_str(),
                  tolerance, maxIter);
}

class ConjugateGradientSolver : public PressureSolver
{
public:
    ConjugateGradientSolver(bool jacobi, double tolerance, int maxIter)
        : jacobi_(jacobi), tolerance_(tolerance), maxIter_(maxIter)
    {
    }

    SolverReport solve(const SparseMatrix& A, const Eigen::VectorXd& b,
                       Eigen::VectorXd& x) override
    {
        if (A.rows() == 0)
        {
            return {};
        }
        return conjugateGradient(A, b, x, tolerance_, maxIter_, jacobi_, work_);
    }

    std::string description() const override
    {
        return describe(jacobi_ ? "diagonal" : "none", tolerance_, maxIter_);
    }

private:
    bool jacobi_;
    double tolerance_;
    int maxIter_;
    ConjugateGradientWork work_;
};

//- The hierarchy is set up anew every setupInterval steps. In between, the last one is kept:
//  the particles move, so the unknowns, their order and the matrix change, and the kept
//  hierarchy follows the unknowns by particle id (SmoothedAggregation::remap); its coarse levels
//  are then those of an older matrix, a weaker preconditioner the more the particles have moved
//  (ppeBenchmark -reuse). A kept hierarchy keeps its finest level's eigenvalue estimate too
//  (SmoothedAggregation::remap): 13-15 % off a step at L/60, 10-15 % off the solve at L/20
//  (benchmarks/README.md, Multigrid setup interval). Its solve is allowed
//  twice the iterations of the last fresh one; a kept hierarchy that needs more, or that the CG
//  finds not positive (the estimate no longer covering the spectrum), is set up anew there and
//  then, and the solve goes on from where it stopped.
class MultigridConjugateGradientSolver : public PressureSolver
{
public:
    MultigridConjugateGradientSolver(double tolerance, int maxIter, int setupInterval)
        : tolerance_(tolerance), maxIter_(maxIter), setupInterval_(setupInterval)
    {
    }

    SolverReport solve(const SparseMatrix& A, const Eigen::VectorXd& b,
                       Eigen::VectorXd& x) override
    {
        if (A.rows() == 0)
        {
            return {};
        }
        const bool keep = stepsSinceSetup_ < setupInterval_ &&
                          ids_.size() == static_cast<std::size_t>(A.rows()) &&
                          !previousIds_.empty();
        ++solves_;
        if (keep)
        {
            multigrid_.remap(A, oldRows());
            ++stepsSinceSetup_;
        }
        else
        {
            multigrid_.setup(A);
            ++setups_;
            stepsSinceSetup_ = 1;
        }
        previousIds_.swap(ids_);
        ids_.clear();
        // At least a few: a fresh solve that started converged says little of the next.
        const int allowed = keep ? std::min(maxIter_, std::max(2 * setupIterations_, 4)) : maxIter_;
        SolverReport report = iterate(A, b, x, allowed);
        if (!keep)
        {
            setupIterations_ = report.iterations;
        }
        else if (!report.converged)
        {
            multigrid_.setup(A); // worn out, or no longer positive
            ++setups_;
            ++setupsWithinASolve_;
            stepsSinceSetup_ = 1;
            const SolverReport rest = iterate(A, b, x, maxIter_ - report.iterations);
            report = {report.iterations + rest.iterations, rest.residual, rest.converged};
        }
        return report;
    }

    bool wantsUnknownIds() const override { return setupInterval_ > 1; }
    void setUnknownIds(const std::vector<Label>& ids) override { ids_ = ids; }

    std::string summary() const override
    {
        if (setupInterval_ == 1)
        {
            return {};
        }
        return format("multigrid setups: %ld in %ld solves, %ld within a solve (the kept "
                      "hierarchy stopped short)",
                      setups_, solves_, setupsWithinASolve_);
    }

    std::string description() const override
    {
        if (setupInterval_ > 1)
        {
            return format("PCG (multigrid preconditioner set up every %d steps, tolerance %g, "
                          "maxIter %d)",
                          setupInterval_, tolerance_, maxIter_);
        }
        return describe("multigrid", tolerance_, maxIter_);
    }

private:
    SolverReport iterate(const SparseMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                         int iterations)
    {
        return preconditionedConjugateGradient(
            A, b, x, tolerance_, iterations,
            [this](const Eigen::VectorXd& r, Eigen::VectorXd& z) { multigrid_.apply(r, z); },
            work_);
    }

    //- For each unknown of this solve, its row in the last solve (-1: not an unknown then).
    std::vector<int> oldRows()
    {
        Label largest = 0;
        for (const Label id : ids_)
        {
            largest = std::max(largest, id);
        }
        for (const Label id : previousIds_)
        {
            largest = std::max(largest, id);
        }
        rowOfId_.assign(static_cast<std::size_t>(largest) + 1, -1);
        for (std::size_t k = 0; k < previousIds_.size(); ++k)
        {
            rowOfId_[static_cast<std::size_t>(previousIds_[k])] = static_cast<int>(k);
        }
        std::vector<int> rows(ids_.size());
        for (std::size_t k = 0; k < ids_.size(); ++k)
        {
            rows[k] = rowOfId_[static_cast<std::size_t>(ids_[k])];
        }
        return rows;
    }

    double tolerance_;
    int maxIter_;
    int setupInterval_;
    int stepsSinceSetup_ = 0;
    int setupIterations_ = 0;
    long solves_ = 0, setups_ = 0, setupsWithinASolve_ = 0;
    std::vector<Label> ids_, previousIds_;
    std::vector<int> rowOfId_;
    SmoothedAggregation multigrid_;
    PreconditionedConjugateGradientWork work_;
};

//- `preconditioner: auto`: the diagonal one below autoMultigridUnknowns unknowns (default
//  40,000), the multigrid set up every multigridSetupInterval steps (10 unless given) from
//  there, chosen at the first solve and kept for the run. benchmarks/README.md (Scaling, "Scaling
//  to a million fluid particles", damBreak, 2 threads): at L/20 (17,000 unknowns) the two are level
//  from rest and the multigrid 3-8 % faster through the impact, where Jacobi needs 72-83
//  iterations a step; at L/30 (56,000) the multigrid is a quarter faster on the AMD EPYC (the
//  Xeon found them level), 1.6 times at L/45 (190,000) and 2.2 at L/60 (440,000), where
//  Jacobi's iterations (150 to 200 a step) have grown like 1/l0. The threshold takes the
//  multigrid where it clearly wins. Where the two cross depends on the caches (both solvers
//  slow down as their matrices leave them), so the size is a key.
class AutoConjugateGradientSolver : public PressureSolver
{
public:
    AutoConjugateGradientSolver(double tolerance, int maxIter, int setupInterval,
                                long autoMultigridUnknowns)
        : tolerance_(tolerance), maxIter_(maxIter), setupInterval_(setupInterval),
          autoMultigridUnknowns_(autoMultigridUnknowns)
    {
    }

    SolverReport solve(const SparseMatrix& A, const Eigen::VectorXd& b,
                       Eigen::VectorXd& x) override
    {
        if (!chosen_ && A.rows() > 0)
        {
            firstUnknowns_ = A.rows();
            if (multigridTaken())
            {
                chosen_ = std::make_unique<MultigridConjugateGradientSolver>(tolerance_, maxIter_,
                                                                             setupInterval_);
                chosen_->setUnknownIds(ids_);
            }
            else
            {
                chosen_ = std::make_unique<ConjugateGradientSolver>(true, tolerance_, maxIter_);
            }
        }
        return chosen_ ? chosen_->solve(A, b, x) : SolverReport{};
    }

    //- Before the choice the ids are kept, in case the multigrid is chosen.
    bool wantsUnknownIds() const override { return !chosen_ || chosen_->wantsUnknownIds(); }
    void setUnknownIds(const std::vector<Label>& ids) override
    {
        if (chosen_)
        {
            chosen_->setUnknownIds(ids);
        }
        else
        {
            ids_ = ids;
        }
    }

    std::string description() const override
    {
        return format("PCG (auto preconditioner: diagonal below %ld unknowns, else multigrid set "
                      "up every %d steps; tolerance %g, maxIter %d)",
                      autoMultigridUnknowns_, setupInterval_, tolerance_, maxIter_);
    }

    std::string summary() const override
    {
        if (!chosen_)
        {
            return {};
        }
        const std::string chose =
            format("auto preconditioner: %s (%ld unknowns at the first solve)",
                   multigridTaken() ? "multigrid" : "diagonal", static_cast<long>(firstUnknowns_));
        const std::string more = chosen_->summary();
        return more.empty() ? chose : chose + "; " + more;
    }

private:
    bool multigridTaken() const { return firstUnknowns_ >= autoMultigridUnknowns_; }

    double tolerance_;
    int maxIter_;
    int setupInterval_;
    long autoMultigridUnknowns_;
    Eigen::Index firstUnknowns_ = 0; // of the first solve, which chose
    std::vector<Label> ids_;
    std::unique_ptr<PressureSolver> chosen_;
};

template<class Preconditioner>
class EigenConjugateGradientSolver : public PressureSolver
{
public:
    EigenConjugateGradientSolver(std::string name, double tolerance, int maxIter)
        : name_(std::move(name)), tolerance_(tolerance), maxIter_(maxIter)
    {
    }

    SolverReport solve(const SparseMatrix& A, const Eigen::VectorXd& b,
                       Eigen::VectorXd& x) override
    {
        if (A.rows() == 0)
        {
            return {};
        }
        solver_.setTolerance(tolerance_);
        solver_.setMaxIterations(maxIter_);
        solver_.compute(A);
        x = solver_.solveWithGuess(b, x);
        return {static_cast<int>(solver_.iterations()), solver_.error(),
                solver_.info() == Eigen::Success};
    }

    std::string description() const override
    {
        return describe(name_, tolerance_, maxIter_);
    }

private:
    std::string name_;
    double tolerance_;
    int maxIter_;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Preconditioner> solver_;
};

const std::vector<std::string>& preconditionerNames()
{
    static const std::vector<std::string> names{"auto", "diagonal", "incompleteCholesky",
                                                "multigrid", "none"};
    return names;
}
} // namespace

std::unique_ptr<PressureSolver> makeConjugateGradientSolver(const Dictionary& dict)
{
    const std::string preconditioner =
        dict.getWordOrDefault("preconditioner", "diagonal", preconditionerNames());
    const double tolerance = dict.getOrDefault<double>("tolerance", 1.0e-8, openInterval(0, 1));
    const int maxIter = dict.getOrDefault<int>("maxIter", 1000, positiveInteger());
    // Read whatever the preconditioner, so switching to multigrid needs no other edit. auto's
    // multigrid is set up every 10 steps unless the key says otherwise (benchmarks/README.md,
    // Multigrid setup interval: a fifth to a quarter off a step at L/45 and L/60).
    const int setupInterval = dict.getOrDefault<int>(
        "multigridSetupInterval", preconditioner == "auto" ? 10 : 1, positiveInteger());
    const int autoMultigridUnknowns =
        dict.getOrDefault<int>("autoMultigridUnknowns", 40000, positiveInteger());
    if (preconditioner == "auto")
    {
        return std::make_unique<AutoConjugateGradientSolver>(tolerance, maxIter, setupInterval,
                                                             autoMultigridUnknowns);
    }
    if (preconditioner == "multigrid")
    {
        return std::make_unique<MultigridConjugateGradientSolver>(tolerance, maxIter,
                                                                  setupInterval);
    }
    if (preconditioner == "incompleteCholesky")
    {
        using IC = Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>>;
        return std::make_unique<EigenConjugateGradientSolver<IC>>(preconditioner, tolerance,
                                                                  maxIter);
    }
    return std::make_unique<ConjugateGradientSolver>(preconditioner == "diagonal", tolerance,
                                                     maxIter);
}
} // namespace mps
