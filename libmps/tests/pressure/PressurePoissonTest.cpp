// SPDX-License-Identifier: GPL-3.0-or-later
//- The PPE matrix of a disturbed block of fluid with a free surface is symmetric with a
//  positive diagonal, and the iterative (PCG) and direct (CHOLMOD) solutions agree.
#include "JitteredBlock.hpp"

#include "dictionary/Dictionary.hpp"
#include "pressure/PressureSolver.hpp"

#include <gtest/gtest.h>

namespace
{
//- An 8^3 block: about 500 particles, surface all around.
struct Block : mps::test::JitteredBlock
{
    explicit Block(double reLap) : JitteredBlock(8, reLap, 42) {}
};

double relativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
    return (a - b).norm() / b.norm();
}

class PressurePoisson : public ::testing::TestWithParam<double>
{
};

TEST_P(PressurePoisson, matrixIsSymmetricWithPositiveDiagonal)
{
    Block block(GetParam());
    const auto& A = block.system.matrix();
    ASSERT_GT(A.rows(), 50); // the block has an interior
    EXPECT_EQ(block.grounded, 0u);
    const mps::SparseMatrix At = A.transpose();
    EXPECT_EQ((A - At).norm(), 0.0);
    for (Eigen::Index k = 0; k < A.rows(); ++k)
    {
        EXPECT_GT(A.coeff(k, k), 0.0);
    }
}

TEST_P(PressurePoisson, conjugateGradientAgreesWithCholmod)
{
    Block block(GetParam());
    const auto pcg = mps::makePressureSolver(mps::Dictionary::fromString(
        "solver: PCG\npreconditioner: diagonal\ntolerance: 1.0e-12\nmaxIter: 5000", "pcg"));
    const auto ic = mps::makePressureSolver(mps::Dictionary::fromString(
        "solver: PCG\npreconditioner: incompleteCholesky\ntolerance: 1.0e-12", "ic"));
    const auto direct =
        mps::makePressureSolver(mps::Dictionary::fromString("solver: cholmod", "cholmod"));
    const auto& A = block.system.matrix();
    const auto& b = block.system.rhs();
    Eigen::VectorXd xDirect = Eigen::VectorXd::Zero(A.rows());
    Eigen::VectorXd xPcg = xDirect, xIc = xDirect;
    ASSERT_TRUE(direct->solve(A, b, xDirect).converged);
    ASSERT_TRUE(pcg->solve(A, b, xPcg).converged);
    ASSERT_TRUE(ic->solve(A, b, xIc).converged);
    EXPECT_LT((b - A * xDirect).norm() / b.norm(), 1e-10);
    EXPECT_LT(relativeDifference(xPcg, xDirect), 1e-8);
    EXPECT_LT(relativeDifference(xIc, xDirect), 1e-8);
}

TEST(PressurePoisson, warmStartFromTheSolutionNeedsNoIteration)
{
    Block block(2.1);
    const auto pcg = mps::makePressureSolver(
        mps::Dictionary::fromString("solver: PCG\ntolerance: 1.0e-8", "pcg"));
    const auto& A = block.system.matrix();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const auto cold = pcg->solve(A, block.system.rhs(), x);
    const auto warm = pcg->solve(A, block.system.rhs(), x);
    EXPECT_GT(cold.iterations, 5);
    EXPECT_LE(warm.iterations, 1);
}

TEST(PressurePoisson, isolatedGroupIsGrounded)
{
    // Two particles far from anything, both marked unknown: a singular 2x2 block unless one
    // of them is made Dirichlet.
    mps::Particles particles;
    particles.add(mps::Vector(0, 0, 0), mps::ParticleType::fluid);
    particles.add(mps::Vector(0.01, 0, 0), mps::ParticleType::fluid);
    particles.numberDensity = {2.0, 1.0};
    mps::CellList cells;
    mps::NeighbourList neighbours;
    cells.build(particles.position, 0.021, 3);
    neighbours.build(particles.position, cells, 0.021, {1, 1});
    std::vector<char> unknown{1, 1};
    EXPECT_EQ(mps::groundIsolatedGroups(particles, neighbours, 0.021, unknown), 1u);
    EXPECT_EQ(unknown, (std::vector<char>{1, 0})); // the looser particle carries P = 0
}

INSTANTIATE_TEST_SUITE_P(Radii, PressurePoisson, ::testing::Values(2.1, 4.0));
} // namespace
