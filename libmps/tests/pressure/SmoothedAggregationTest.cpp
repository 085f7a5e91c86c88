// SPDX-License-Identifier: GPL-3.0-or-later
//- The smoothed-aggregation multigrid preconditioner (`preconditioner: multigrid`): CG with it
//  reaches the answer of the Jacobi PCG on the same PPE; its iterations stay bounded while the
//  Jacobi iterations grow with the size; the V-cycle is symmetric and positive, as CG needs; the
//  answer is bitwise the same with one thread and with two; rows coupled to no other stay off the
//  coarse levels; a kept hierarchy follows its unknowns by id, and one that no longer fits the
//  new matrix is set up anew within the solve; the CG stops on a preconditioner that is not
//  positive; `preconditioner: auto` takes the multigrid from its size.
#include "JitteredBlock.hpp"

#include "core/Parallel.hpp"
#include "dictionary/Dictionary.hpp"
#include "pressure/PressureSolver.hpp"
#include "pressure/conjugateGradient.hpp"
#include "pressure/preconditionedConjugateGradient.hpp"
#include "pressure/pressurePoissonSource.hpp"
#include "pressure/smoothedAggregation.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <numeric>
#include <string>

namespace
{
//- The jittered block of JitteredBlock as a tank: the top layer is the free surface (P = 0) and
//  the other five faces are closed (their rows lack the neighbours beyond, a zero normal
//  gradient), so the unknowns lie up to `side` particles from a Dirichlet one, as in damBreak.
//  (JitteredBlock's own PPE has a surface all round and, from the jitter, inside: Jacobi PCG
//  needs only about 30 iterations on it whatever its size.)
struct Tank
{
    mps::test::JitteredBlock block;
    mps::PressurePoissonSystem system;

    Tank(int side, unsigned seed) : block(side, 2.1, seed)
    {
        const auto& particles = block.particles;
        const auto& p = block.parameters;
        mps::CellList cells;
        mps::NeighbourList neighbours;
        const std::vector<char> all(particles.size(), 1);
        cells.build(particles.position, p.largestRadius(), 3);
        neighbours.build(particles.position, cells, p.largestRadius(), all);
        std::vector<char> unknown(particles.size());
        std::vector<double> source(particles.size());
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            unknown[i] = particles.position[i].z() < (side - 1.5) * p.l0;
            source[i] = mps::pressurePoissonSource(particles.numberDensity[i], p.reference.n0,
                                                   1000.0, 1e-3);
        }
        system.setUnknowns(unknown);
        system.assemble(particles, neighbours, source, p);
    }
};

std::unique_ptr<mps::PressureSolver> multigridSolver(double tolerance, int setupInterval = 1)
{
    char text[160];
    std::snprintf(text, sizeof text,
                  "solver: PCG\npreconditioner: multigrid\ntolerance: %g\nmaxIter: 1000\n"
                  "multigridSetupInterval: %d",
                  tolerance, setupInterval);
    return mps::makePressureSolver(mps::Dictionary::fromString(text, "mpsSolution"));
}

struct Solution
{
    Eigen::VectorXd x;
    int iterations = 0;
};

Solution jacobi(const mps::PressurePoissonSystem& system, double tolerance)
{
    Solution s{Eigen::VectorXd::Zero(system.matrix().rows())};
    mps::ConjugateGradientWork work;
    const auto report =
        mps::conjugateGradient(system.matrix(), system.rhs(), s.x, tolerance, 5000, true, work);
    EXPECT_TRUE(report.converged);
    s.iterations = report.iterations;
    return s;
}

Solution multigrid(const mps::PressurePoissonSystem& system, double tolerance)
{
    Solution s{Eigen::VectorXd::Zero(system.matrix().rows())};
    const auto report = multigridSolver(tolerance)->solve(system.matrix(), system.rhs(), s.x);
    EXPECT_TRUE(report.converged);
    EXPECT_LT((system.rhs() - system.matrix() * s.x).norm() / system.rhs().norm(),
              1.01 * tolerance);
    s.iterations = report.iterations;
    return s;
}

TEST(SmoothedAggregation, sameAnswerAsJacobiPcg)
{
    // Both stop at |r| < 1e-12 |b|; the error is then at most cond(A) 1e-12, and cond(A) of a
    // PPE 24 particles deep is of the order of 10 24^2 (a Laplacian), so 1e-7 leaves room.
    const Tank tank(24, 7);
    const Solution reference = jacobi(tank.system, 1e-12);
    const Solution x = multigrid(tank.system, 1e-12);
    EXPECT_LT((x.x - reference.x).norm() / reference.x.norm(), 1e-7);
}

TEST(SmoothedAggregation, iterationsBoundedAsTheBlockGrows)
{
    // 1,728 and 27,000 particles: Jacobi PCG's iterations grow about like the depth (1/l0),
    // 54 to 147 when this test was written; the multigrid's stay near 15 at both (14 and 17).
    const Tank small(12, 7), large(30, 7);
    const int jacobiSmall = jacobi(small.system, 1e-8).iterations;
    const int jacobiLarge = jacobi(large.system, 1e-8).iterations;
    const int multigridSmall = multigrid(small.system, 1e-8).iterations;
    const int multigridLarge = multigrid(large.system, 1e-8).iterations;
    std::printf("Jacobi PCG %d and %d iterations, multigrid %d and %d\n", jacobiSmall,
                jacobiLarge, multigridSmall, multigridLarge);
    EXPECT_GT(jacobiLarge, 1.6 * jacobiSmall); // the sizes are far enough apart to tell
    EXPECT_LE(multigridSmall, 20);
    EXPECT_LE(multigridLarge, 20);
    EXPECT_LT(multigridLarge, jacobiLarge / 4);
}

TEST(SmoothedAggregation, cycleIsSymmetricAndPositive)
{
    const Tank tank(20, 11);
    const auto& A = tank.system.matrix();
    mps::SmoothedAggregation M;
    M.setup(A);
    ASSERT_GE(M.levels(), 2); // there is a coarse level to test
    Eigen::VectorXd r1(A.rows()), r2(A.rows()), z1, z2;
    for (Eigen::Index k = 0; k < A.rows(); ++k)
    {
        r1[k] = std::sin(0.37 * static_cast<double>(k));
        r2[k] = std::cos(1.91 * static_cast<double>(k) + 0.5);
    }
    M.apply(r1, z1);
    M.apply(r2, z2);
    EXPECT_NEAR(r2.dot(z1), r1.dot(z2), 1e-12 * r1.norm() * z2.norm());
    EXPECT_GT(r1.dot(z1), 0.0);
    EXPECT_GT(r2.dot(z2), 0.0);
}

TEST(SmoothedAggregation, sameBitsWithOneThreadAndTwo)
{
    const Tank tank(20, 7);
    const int threads = mps::threadCount();
    Eigen::VectorXd x[2];
    for (int t = 0; t < 2; ++t)
    {
        mps::setThreadCount(t + 1);
        x[t] = multigrid(tank.system, 1e-8).x;
    }
    mps::setThreadCount(threads);
    EXPECT_EQ(x[0], x[1]); // bit for bit
}
//- The entries of A, to build a matrix from it and more.
std::vector<Eigen::Triplet<double>> entriesOf(const mps::SparseMatrix& A)
{
    std::vector<Eigen::Triplet<double>> entries;
    for (Eigen::Index i = 0; i < A.rows(); ++i)
    {
        for (mps::SparseMatrix::InnerIterator it(A, i); it; ++it)
        {
            entries.emplace_back(static_cast<int>(i), static_cast<int>(it.col()), it.value());
        }
    }
    return entries;
}

//- The square matrix of size n with these entries (repeated ones added).
mps::SparseMatrix matrixOf(Eigen::Index n, const std::vector<Eigen::Triplet<double>>& entries)
{
    mps::SparseMatrix M(n, n);
    M.setFromTriplets(entries.begin(), entries.end());
    return M;
}

//- B = Q A Q^T with row k of A as row order[k] of B: the same PPE with its unknowns renumbered.
mps::SparseMatrix renumbered(const mps::SparseMatrix& A, const std::vector<int>& order)
{
    std::vector<Eigen::Triplet<double>> entries;
    for (const auto& e : entriesOf(A))
    {
        entries.emplace_back(order[static_cast<std::size_t>(e.row())],
                             order[static_cast<std::size_t>(e.col())], e.value());
    }
    return matrixOf(A.rows(), entries);
}

TEST(SmoothedAggregation, keptHierarchyFollowsTheUnknownsById)
{
    // multigridSetupInterval 10: the second solve keeps the first's hierarchy. Its unknowns
    // come in another order (reversed, as a re-sort by cell would shuffle them) and a tenth of
    // them are new (ids never seen: they take a kept neighbour's prolongator row). The answer
    // is still the system's, and the kept hierarchy costs hardly more iterations than a fresh
    // one (here the matrix is the same, renumbered).
    const Tank tank(24, 7);
    const auto& A = tank.system.matrix();
    const auto n = static_cast<std::size_t>(A.rows());
    auto solver = multigridSolver(1e-10, 10);
    ASSERT_TRUE(solver->wantsUnknownIds());
    std::vector<mps::Label> ids(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        ids[k] = static_cast<mps::Label>(k);
    }
    solver->setUnknownIds(ids);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const auto first = solver->solve(A, tank.system.rhs(), x);
    ASSERT_TRUE(first.converged);

    std::vector<int> order(n);
    std::vector<mps::Label> nextIds(n);
    Eigen::VectorXd b(A.rows());
    for (std::size_t k = 0; k < n; ++k)
    {
        order[k] = static_cast<int>(n - 1 - k);
        nextIds[n - 1 - k] = k % 10 == 3 ? static_cast<mps::Label>(n + k) : ids[k];
        b[static_cast<Eigen::Index>(n - 1 - k)] = tank.system.rhs()[static_cast<Eigen::Index>(k)];
    }
    const mps::SparseMatrix B = renumbered(A, order);
    solver->setUnknownIds(nextIds);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(B.rows());
    const auto kept = solver->solve(B, b, y);
    const Solution fresh = multigrid(tank.system, 1e-10);
    std::printf("fresh hierarchy %d iterations, kept and renumbered %d\n", fresh.iterations,
                kept.iterations);
    ASSERT_TRUE(kept.converged);
    EXPECT_LT((b - B * y).norm() / b.norm(), 1.01e-10);
    Eigen::VectorXd yInOldOrder(B.rows());
    for (std::size_t k = 0; k < n; ++k)
    {
        yInOldOrder[static_cast<Eigen::Index>(k)] = y[order[k]];
    }
    EXPECT_LT((yInOldOrder - x).norm() / x.norm(), 1e-7);
    // Measured 18 and 19 (18 and 18 when the kept hierarchy's eigenvalue estimate was redone;
    // with empty prolongator rows for the new unknowns: 54).
    EXPECT_LE(kept.iterations, fresh.iterations + 2);
    EXPECT_EQ(solver->summary(), "multigrid setups: 1 in 2 solves, 0 within a solve (the kept "
                                 "hierarchy stopped short)");
}

TEST(SmoothedAggregation, uncoupledRowsStayOffTheCoarseLevels)
{
    // The tank's PPE beside 3,000 rows with no off-diagonal entry (unknowns whose neighbours
    // are all Dirichlet): they must not reach the coarse levels as singletons.
    const Tank tank(16, 7);
    const auto& T = tank.system.matrix();
    const Eigen::Index m = T.rows(), k = 3000;
    std::vector<Eigen::Triplet<double>> entries = entriesOf(T);
    for (Eigen::Index i = 0; i < k; ++i)
    {
        entries.emplace_back(static_cast<int>(m + i), static_cast<int>(m + i),
                             T.coeff(0, 0) * (1.0 + 0.001 * static_cast<double>(i)));
    }
    const mps::SparseMatrix A = matrixOf(m + k, entries);
    mps::SmoothedAggregation alone, together;
    alone.setup(T);
    together.setup(A);
    ASSERT_GE(alone.levels(), 2);
    ASSERT_EQ(together.levels(), alone.levels());
    EXPECT_EQ(together.rows(1), alone.rows(1));

    Eigen::VectorXd b(m + k);
    b << tank.system.rhs(), Eigen::VectorXd::Ones(k);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(m + k);
    const auto report = multigridSolver(1e-8)->solve(A, b, x);
    EXPECT_TRUE(report.converged);
    EXPECT_LE(report.iterations, 20);
    EXPECT_LT((b - A * x).norm() / b.norm(), 1.01e-8);
}
TEST(SmoothedAggregation, conjugateGradientStopsOnAPreconditionerThatIsNotPositive)
{
    // z = -r: r.z < 0 from the start. A CG step with it would move away from the answer; the
    // solve must stop there, not converged, and leave the guess as it was.
    const Tank tank(12, 7);
    const auto& A = tank.system.matrix();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    mps::PreconditionedConjugateGradientWork work;
    const auto report = mps::preconditionedConjugateGradient(
        A, tank.system.rhs(), x, 1e-8, 1000,
        [](const Eigen::VectorXd& r, Eigen::VectorXd& z) { z = -r; }, work);
    EXPECT_FALSE(report.converged);
    EXPECT_EQ(report.iterations, 0);
    EXPECT_EQ(x.norm(), 0.0);
}

//- A plus c times the Laplacian of a chain through the unknowns in their order: the same size,
//  still symmetric positive definite, but rho(D^-1 A) near 2 (the chain's top mode alternates
//  in sign from row to row) against the tank's 1.3 or so.
mps::SparseMatrix withStiffChain(const mps::SparseMatrix& A, double c)
{
    std::vector<Eigen::Triplet<double>> entries = entriesOf(A);
    for (int k = 0; k + 1 < A.rows(); ++k)
    {
        entries.emplace_back(k, k, c);
        entries.emplace_back(k + 1, k + 1, c);
        entries.emplace_back(k, k + 1, -c);
        entries.emplace_back(k + 1, k, -c);
    }
    return matrixOf(A.rows(), entries);
}

TEST(SmoothedAggregation, keptHierarchyThatNoLongerFitsIsSetUpAnew)
{
    // multigridSetupInterval 10 keeps the hierarchy, and the finest level's eigenvalue estimate,
    // between setups. The second matrix's spectrum reaches far beyond the estimate (rho(D^-1 B)
    // about 1.95 against 1.29) and its coarse levels are not those of B: with the kept cycle M,
    // M^-1 B is about 41 on the chain's top mode (a cycle that fits keeps it within (0, 1]).
    // Its solve must stop at its allowance (twice the first solve's iterations) and go on with
    // a new setup to the answer.
    const Tank tank(16, 7);
    const auto& A = tank.system.matrix();
    const auto n = static_cast<std::size_t>(A.rows());
    const mps::SparseMatrix B = withStiffChain(A, 20 * A.coeff(0, 0));
    std::vector<int> sameRows(n);
    std::iota(sameRows.begin(), sameRows.end(), 0);
    auto solver = multigridSolver(1e-10, 10);
    const std::vector<mps::Label> ids(sameRows.begin(), sameRows.end());
    solver->setUnknownIds(ids);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const auto first = solver->solve(A, tank.system.rhs(), x);
    ASSERT_TRUE(first.converged);
    solver->setUnknownIds(ids);
    const Eigen::VectorXd b = tank.system.rhs();
    Eigen::VectorXd y = Eigen::VectorXd::Zero(B.rows());
    const auto kept = solver->solve(B, b, y);
    Eigen::VectorXd yFresh = Eigen::VectorXd::Zero(B.rows());
    const auto fresh = multigridSolver(1e-10)->solve(B, b, yFresh);
    std::printf("first %d iterations; second with the kept hierarchy %d, fresh %d\n",
                first.iterations, kept.iterations, fresh.iterations);
    ASSERT_TRUE(kept.converged);
    EXPECT_LT((b - B * y).norm() / b.norm(), 1.01e-10);
    // More than the allowance: the kept hierarchy did not reach the answer and a new one did
    // (measured 17; 81 = 34 kept + 47 after the new setup; 76 fresh from zero). No more than
    // the allowance and a fresh solve from zero.
    EXPECT_GT(kept.iterations, 2 * first.iterations);
    EXPECT_LE(kept.iterations, 2 * first.iterations + fresh.iterations);
    EXPECT_EQ(solver->summary(), "multigrid setups: 2 in 2 solves, 1 within a solve (the kept "
                                 "hierarchy stopped short)");
}
TEST(SmoothedAggregation, autoTakesTheMultigridFromItsSize)
{
    // preconditioner auto: below autoMultigridUnknowns the diagonal one (Jacobi's iterations),
    // from there the multigrid (a few); both reach the tolerance, and the summary says which
    // was taken at how many unknowns.
    const Tank tank(14, 7);
    const auto& A = tank.system.matrix();
    const auto solveWith = [&](int autoMultigridUnknowns, std::string& summary)
    {
        auto solver = mps::makePressureSolver(mps::Dictionary::fromString(
            "solver: PCG\npreconditioner: auto\ntolerance: 1e-8\nmaxIter: 1000\n"
            "autoMultigridUnknowns: " + std::to_string(autoMultigridUnknowns), "mpsSolution"));
        Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
        const auto report = solver->solve(A, tank.system.rhs(), x);
        EXPECT_TRUE(report.converged);
        EXPECT_LT((tank.system.rhs() - A * x).norm() / tank.system.rhs().norm(), 1.01e-8);
        summary = solver->summary();
        return report.iterations;
    };
    const std::string rows = std::to_string(A.rows());
    std::string below, from;
    const int diagonal = solveWith(static_cast<int>(A.rows()) + 1, below);
    const int multigrid = solveWith(static_cast<int>(A.rows()), from);
    EXPECT_EQ(below, "auto preconditioner: diagonal (" + rows + " unknowns at the first solve)");
    EXPECT_EQ(from, "auto preconditioner: multigrid (" + rows + " unknowns at the first solve); "
                    "multigrid setups: 1 in 1 solves, 0 within a solve (the kept hierarchy "
                    "stopped short)");
    EXPECT_EQ(diagonal, jacobi(tank.system, 1e-8).iterations);
    EXPECT_LT(multigrid, diagonal / 2);
}
} // namespace
