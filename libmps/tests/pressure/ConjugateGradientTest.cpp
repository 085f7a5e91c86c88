// SPDX-License-Identifier: GPL-3.0-or-later
//- Our parallel PCG against Eigen's ConjugateGradient on the same PPE matrices: the same
//  iterations (ours counts the matrix products, Eigen does not count the last one) and the same
//  answer to 1e-10 relative; and bitwise the same answer with one thread and with two.
#include "JitteredBlock.hpp"

#include "core/Parallel.hpp"
#include "pressure/conjugateGradient.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <gtest/gtest.h>

namespace
{
//- The PPE of a jittered cube of side particles (free surface all around) at radius reLap l0.
mps::PressurePoissonSystem jitteredCube(int side, double reLap)
{
    return mps::test::JitteredBlock(side, reLap, 7).system;
}

class ConjugateGradient : public ::testing::TestWithParam<double>
{
};

TEST_P(ConjugateGradient, sameIterationsAndAnswerAsEigen)
{
    const auto system = jitteredCube(16, GetParam());
    const auto& A = system.matrix();
    const auto& b = system.rhs();
    ASSERT_GT(A.rows(), 1000);
    for (const double tolerance : {1e-8, 1e-12})
    {
        Eigen::ConjugateGradient<mps::SparseMatrix, Eigen::Lower | Eigen::Upper> eigen;
        eigen.setTolerance(tolerance);
        eigen.setMaxIterations(5000);
        eigen.compute(A);
        const Eigen::VectorXd xEigen = eigen.solveWithGuess(b, Eigen::VectorXd::Zero(A.rows()));
        ASSERT_EQ(eigen.info(), Eigen::Success);

        Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
        mps::ConjugateGradientWork work;
        const auto report = mps::conjugateGradient(A, b, x, tolerance, 5000, true, work);
        ASSERT_TRUE(report.converged);
        EXPECT_EQ(report.iterations, eigen.iterations() + 1) << "tolerance " << tolerance;
        EXPECT_LT((x - xEigen).norm() / xEigen.norm(), 1e-10) << "tolerance " << tolerance;
        EXPECT_LT((b - A * x).norm() / b.norm(), tolerance * 1.01);
    }
}

TEST_P(ConjugateGradient, sameBitsWithOneThreadAndTwo)
{
    const auto system = jitteredCube(16, GetParam());
    const auto& A = system.matrix();
    const int threads = mps::threadCount();
    Eigen::VectorXd x[2];
    for (int t = 0; t < 2; ++t)
    {
        mps::setThreadCount(t + 1);
        x[t] = Eigen::VectorXd::Zero(A.rows());
        mps::ConjugateGradientWork work;
        mps::conjugateGradient(A, system.rhs(), x[t], 1e-8, 5000, true, work);
    }
    mps::setThreadCount(threads);
    EXPECT_EQ(x[0], x[1]); // bit for bit
}

INSTANTIATE_TEST_SUITE_P(Radii, ConjugateGradient, ::testing::Values(2.1, 4.0));
} // namespace
