// SPDX-License-Identifier: GPL-3.0-or-later
//- pressureLaplacian divergenceOfGradient (pressure/divergenceOfGradient.hpp), its matrix: on
//  the tank of ProjectionTank.hpp, A is the divergence of the gradient as the operators
//  compute them, sorted and symmetric, its b the mixed source at gamma 0, the same bits with 1
//  and 2 threads; the corrected G is correctedPressureGradient's fit, exact for a linear
//  pressure. (The correction it makes: ProjectionCorrectionTest.cpp.)
#include "ProjectionTank.hpp"

#include <gtest/gtest.h>

namespace
{
using mps::test::Tank;
using mps::test::dt;
using mps::test::rho;

TEST(DivergenceOfGradient, isTheDivergenceOfTheGradientAsTheOperatorsComputeThem)
{
    Tank tank;
    mps::PressurePoissonSystem system;
    tank.assemble(system, 0);
    const mps::SparseMatrix& a = system.matrix();
    const mps::SparseMatrix transposed = a.transpose();
    EXPECT_LT((a - transposed).norm(), 1e-12 * a.norm());
    // Compressed, with the columns of every row sorted, as the solvers expect.
    ASSERT_TRUE(a.isCompressed());
    for (Eigen::Index row = 0; row < a.rows(); ++row)
    {
        const int* begin = a.innerIndexPtr() + a.outerIndexPtr()[row];
        const int* end = a.innerIndexPtr() + a.outerIndexPtr()[row + 1];
        EXPECT_TRUE(std::is_sorted(begin, end) && std::adjacent_find(begin, end) == end)
            << "row " << row;
    }
    // b = (rho/dt) G^T u* is the mixed source at gamma 0, -(rho/dt) <div u*>: D = -G^T.
    for (std::size_t k = 0; k < system.unknownCount(); ++k)
    {
        const std::size_t i = system.particleOf(k);
        EXPECT_NEAR(system.rhs()[static_cast<Eigen::Index>(k)], tank.source[i],
                    1e-11 * system.rhs().cwiseAbs().maxCoeff())
            << "unknown " << k;
    }

    // A random pressure P on the unknowns: G P is eq. (8) with the dummies at P = 0, and A P
    // is -<div (G P)> on every unknown that a fluid particle reaches, P itself on the others.
    std::mt19937 random(3);
    std::uniform_real_distribution<double> pressure(-100, 1000);
    Eigen::VectorXd p(static_cast<Eigen::Index>(system.unknownCount()));
    for (Eigen::Index k = 0; k < p.size(); ++k)
    {
        p[k] = pressure(random);
    }
    const std::vector<mps::Vector> gp = tank.systemGradient(system, p);
    for (std::size_t f = 0; f < tank.fluidCount(); ++f)
    {
        const mps::Vector expected = mps::pressureGradient(
            f, tank.particles, tank.neighbours[f], tank.parameters,
            mps::GradientVariant::symmetric, true);
        EXPECT_LT((gp[f] - expected).norm(), 1e-11 * expected.norm()) << "fluid " << f;
    }
    const Eigen::VectorXd ap = a * p;
    const std::vector<std::int32_t> empty = tank.emptyColumns(system);
    ASSERT_GT(empty.size(), 0u); // the floor's outer ring
    const double scale = ap.cwiseAbs().maxCoeff();
    std::size_t checked = 0;
    for (Eigen::Index k = 0; k < p.size(); ++k)
    {
        const std::size_t i = system.particleOf(static_cast<std::size_t>(k));
        const bool isEmpty = std::find(empty.begin(), empty.end(), k) != empty.end();
        const double expected =
            isEmpty ? p[k]
                    : -mps::divergence(i, tank.particles.position, gp, tank.neighbours[i],
                                       tank.parameters);
        EXPECT_NEAR(ap[k], expected, 1e-11 * scale) << "unknown " << k;
        checked += !isEmpty;
    }
    EXPECT_GT(checked, 200u); // the interior fluid and the floor under it
}

TEST(DivergenceOfGradient, sameBitsWithOneThreadAndTwo)
{
    const Tank tank;
    const int threads = mps::threadCount();
    const auto assembled = [&](int n)
    {
        mps::setThreadCount(n);
        mps::PressurePoissonSystem system;
        tank.assemble(system, 0.1, mps::GradientVariant::corrected);
        return system;
    };
    const mps::PressurePoissonSystem one = assembled(1), two = assembled(2);
    mps::setThreadCount(threads);
    const mps::SparseMatrix &a = one.matrix(), &b = two.matrix();
    ASSERT_EQ(a.nonZeros(), b.nonZeros());
    EXPECT_TRUE(std::equal(a.valuePtr(), a.valuePtr() + a.nonZeros(), b.valuePtr()));
    EXPECT_TRUE(std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(),
                           b.innerIndexPtr()));
    EXPECT_TRUE(one.rhs() == two.rhs());
}

TEST(DivergenceOfGradient, theCorrectedGradientIsTheFitAloneAndExactForALinearPressure)
{
    Tank tank;
    // Every fluid and wall particle an unknown (no free surface), so that every pair partner
    // carries the pressure below.
    for (std::size_t i = 0; i < tank.particles.size(); ++i)
    {
        tank.unknown[i] = tank.particles.type[i] != mps::ParticleType::dummy;
    }
    mps::PressurePoissonSystem system;
    tank.assemble(system, 0, mps::GradientVariant::corrected);
    // P = 3 + 2000 x - 500 y + 9800 z: (G P)_f is correctedPressureGradient's fit and the
    // exact gradient on every fluid particle (the corner ones too: C_f is well conditioned).
    const mps::Vector slope(2000, -500, 9800);
    Eigen::VectorXd p(static_cast<Eigen::Index>(system.unknownCount()));
    for (std::size_t k = 0; k < system.unknownCount(); ++k)
    {
        p[static_cast<Eigen::Index>(k)] =
            3 + slope.dot(tank.particles.position[system.particleOf(k)]);
    }
    const std::vector<mps::Vector> gp = tank.systemGradient(system, p);
    for (std::size_t f = 0; f < tank.fluidCount(); ++f)
    {
        const mps::Vector fit = mps::correctedPressureGradient(
            f, tank.particles, tank.neighbours[f], tank.parameters, mps::CorrectedFit::all,
            mps::CorrectedRepulsion::none);
        EXPECT_LT((gp[f] - fit).norm(), 1e-9 * slope.norm()) << "fluid " << f;
        EXPECT_LT((gp[f] - slope).norm(), 1e-9 * slope.norm()) << "fluid " << f;
    }
}
} // namespace
