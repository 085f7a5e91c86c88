// SPDX-License-Identifier: GPL-3.0-or-later
//- pressureLaplacian divergenceOfGradient (pressure/divergenceOfGradient.hpp), its correction:
//  on the tank of ProjectionTank.hpp, with a random u*, the corrected velocity has zero
//  divergence at every unknown and the correction takes out exactly |u* - u|^2 of kinetic
//  energy (an orthogonal projection), with the symmetric G and the corrected one. With the
//  stabilization eps S, the divergence left and the energy taken out beyond |u* - u|^2 are
//  exactly -(dt/rho) eps S P and 2 eps (dt/rho)^2 P.S P. The standard Laplacian leaves a
//  divergence: the check can fail.
#include "ProjectionTank.hpp"

#include <gtest/gtest.h>

namespace
{
using mps::test::Tank;
using mps::test::dt;
using mps::test::l0;
using mps::test::rho;

using mps::test::kinetic;
using mps::test::Kinetic;

TEST(DivergenceOfGradient, theCorrectedProjectionIsOrthogonalToo)
{
    Tank tank;
    const std::vector<mps::Vector> uStar = tank.particles.velocity;
    mps::PressurePoissonSystem system;
    const std::vector<mps::Vector> u =
        tank.projected(system, 0, mps::GradientVariant::corrected);
    // Its divergence is -G^T u (a sum form, not divergence.hpp's): zero to round-off.
    const mps::SparseMatrix& g = system.projectionGradient();
    Eigen::VectorXd star(g.rows()), after(g.rows());
    star.setZero();
    after.setZero();
    for (std::size_t f = 0; f < tank.fluidCount(); ++f) // fluid rows in particle order
    {
        for (int axis = 0; axis < 3; ++axis)
        {
            star[static_cast<Eigen::Index>(3 * f + axis)] = uStar[f][axis];
            after[static_cast<Eigen::Index>(3 * f + axis)] = u[f][axis];
        }
    }
    const double before = (g.transpose() * star).cwiseAbs().maxCoeff();
    ASSERT_GT(before, 1.0);
    EXPECT_LT((g.transpose() * after).cwiseAbs().maxCoeff(), 1e-9 * before);
    const Kinetic k = kinetic(tank, uStar, u);
    EXPECT_GT(k.removed, 0.01 * k.star);
    EXPECT_NEAR(k.star - k.after, k.removed, 1e-9 * k.star);
}

TEST(DivergenceOfGradient, correctsToZeroDivergenceByAnOrthogonalProjection)
{
    Tank tank;
    const std::vector<mps::Vector> uStar = tank.particles.velocity;
    const double before = tank.largestDivergence(uStar);
    ASSERT_GT(before, 1.0); // random velocities of 0.1 m/s over 0.01 m: about 10 per s

    mps::PressurePoissonSystem system;
    const std::vector<mps::Vector> u = tank.projected(system, 0);
    // CG to 1e-14 of |b|: the divergence left is round-off.
    EXPECT_LT(tank.largestDivergence(u), 1e-9 * before);

    // Pythagoras: |u*|^2 = |u|^2 + |u* - u|^2, so the kinetic energy falls by |u* - u|^2 / 2.
    const Kinetic k = kinetic(tank, uStar, u);
    EXPECT_GT(k.removed, 0.01 * k.star);
    EXPECT_NEAR(k.star - k.after, k.removed, 1e-9 * k.star);
    // The unknowns no fluid particle reaches carry P = 0.
    for (std::size_t k = 0; k < system.unknownCount(); ++k)
    {
        const std::size_t i = system.particleOf(k);
        if (tank.particles.type[i] == mps::ParticleType::wall &&
            (tank.particles.position[i].x() < -2.5 * l0 ||
             tank.particles.position[i].x() > 9.5 * l0))
        {
            EXPECT_EQ(tank.particles.pressure[i], 0.0) << "wall particle " << i;
        }
    }
}

TEST(DivergenceOfGradient, theStabilizedProjectionTakesOutMoreThanItsCorrection)
{
    Tank tank;
    const std::vector<mps::Vector> uStar = tank.particles.velocity;
    const double eps = 0.1;
    mps::PressurePoissonSystem system, standard;
    const std::vector<mps::Vector> u = tank.projected(system, eps);
    standard.setUnknowns(tank.unknown);
    standard.assemble(tank.particles, tank.neighbours, tank.source, tank.parameters);
    Eigen::VectorXd p;
    system.gather(tank.particles.pressure, p);
    const Eigen::VectorXd sp = standard.matrix() * p;

    const Kinetic k = kinetic(tank, uStar, u);
    double stabilizing = 2 * eps * (dt / rho) * (dt / rho) * p.dot(sp);
    EXPECT_GT(stabilizing, 1e-3 * k.removed); // the term is there, and positive
    // The rows of the unknowns no fluid reaches (a 1 on the diagonal, gradientMatrix) are a
    // positive semi-definite part of A too: with eps S they carry a pressure, and take out
    // 2 (dt/rho)^2 P_k^2 each.
    for (const std::int32_t k : tank.emptyColumns(system))
    {
        stabilizing += 2 * (dt / rho) * (dt / rho) * p[k] * p[k];
    }
    EXPECT_NEAR(k.star - k.after, k.removed + stabilizing, 1e-9 * k.star);

    // The divergence left is -(dt/rho) eps S P, unknown by unknown (the floor's outer ring
    // included: no fluid reaches it, and its S row is its own).
    double largest = 0;
    for (std::size_t k = 0; k < system.unknownCount(); ++k)
    {
        const std::size_t i = system.particleOf(k);
        const double left =
            mps::divergence(i, tank.particles.position, u, tank.neighbours[i], tank.parameters);
        const double expected = -(dt / rho) * eps * sp[static_cast<Eigen::Index>(k)];
        if (tank.particles.type[i] == mps::ParticleType::fluid)
        {
            EXPECT_NEAR(left, expected, 1e-9 * tank.largestDivergence(uStar)) << "unknown " << k;
        }
        largest = std::max(largest, std::abs(left));
    }
    EXPECT_LT(largest, 0.5 * tank.largestDivergence(uStar));
}

TEST(DivergenceOfGradient, theStandardLaplacianLeavesADivergence)
{
    Tank tank;
    const double before = tank.largestDivergence(tank.particles.velocity);
    mps::PressurePoissonSystem system;
    system.setUnknowns(tank.unknown);
    system.assemble(tank.particles, tank.neighbours, tank.source, tank.parameters);
    tank.solve(system);
    std::vector<mps::Vector> u = tank.particles.velocity;
    for (std::size_t f = 0; f < tank.fluidCount(); ++f)
    {
        u[f] -= dt / rho * tank.gradient(f);
    }
    // The approximate projection of MPS: the Laplacian model is not D G.
    EXPECT_GT(tank.largestDivergence(u), 0.05 * before);
}
} // namespace
