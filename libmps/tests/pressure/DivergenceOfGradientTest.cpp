// SPDX-License-Identifier: GPL-3.0-or-later
//- pressureLaplacian divergenceOfGradient (pressure/divergenceOfGradient.hpp): on a jittered
//  block of fluid over a wall and two dummy layers, with a random u*, the matrix is the
//  divergence of the gradient as the operators compute them, the corrected velocity has zero
//  MPS divergence at every unknown, and the correction takes out exactly |u* - u|^2 of kinetic
//  energy (an orthogonal projection). With the stabilization eps S, the divergence left and the
//  energy taken out beyond |u* - u|^2 are exactly -(dt/rho) eps S P and 2 eps (dt/rho)^2 P.S P.
//  The standard Laplacian leaves a divergence: the check can fail.
#include "boundary/surfaceDetection.hpp"
#include "core/Parallel.hpp"
#include "kernel/ReferenceValues.hpp"
#include "neighbour/CellList.hpp"
#include "operators/correctedPressureGradient.hpp"
#include "operators/divergence.hpp"
#include "operators/numberDensity.hpp"
#include "operators/pressureGradient.hpp"
#include "pressure/PressurePoissonSystem.hpp"
#include "pressure/divergenceOfGradient.hpp"
#include "pressure/pressurePoissonSource.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace
{
constexpr double l0 = 0.01, rho = 1000, dt = 1e-3;

struct Tank
{
    mps::Particles particles;
    mps::MpsParameters parameters;
    mps::NeighbourList neighbours;
    std::vector<char> unknown;
    std::vector<double> source;

    Tank()
    {
        std::mt19937 random(7);
        std::uniform_real_distribution<double> jitter(-0.1 * l0, 0.1 * l0);
        std::uniform_real_distribution<double> speed(-0.1, 0.1);
        const int side = 7;
        for (int k = 0; k < side; ++k)
            for (int j = 0; j < side; ++j)
                for (int i = 0; i < side; ++i)
                {
                    particles.add(mps::Vector(i * l0 + jitter(random), j * l0 + jitter(random),
                                              k * l0 + jitter(random)),
                                  mps::ParticleType::fluid);
                    particles.velocity.back() =
                        mps::Vector(speed(random), speed(random), speed(random));
                }
        // The floor reaches 3 l0 past the fluid on every side: its outer particles are more
        // than re_grad from any fluid particle, the unknowns with an empty column of G.
        for (int k = 1; k <= 3; ++k)
            for (int j = -3; j < side + 3; ++j)
                for (int i = -3; i < side + 3; ++i)
                {
                    particles.add(mps::Vector(i * l0, j * l0, -k * l0),
                                  k == 1 ? mps::ParticleType::wall : mps::ParticleType::dummy);
                }
        parameters.l0 = l0;
        parameters.rho = rho;
        parameters.reNumberDensity = parameters.reGradient = parameters.reLaplacian = 2.1 * l0;
        parameters.reference = mps::referenceValues(3, l0, 2.1 * l0, 2.1 * l0, 2.1 * l0);

        mps::CellList cells;
        std::vector<char> rows(particles.size());
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            rows[i] = particles.type[i] != mps::ParticleType::dummy;
        }
        cells.build(particles.position, parameters.largestRadius(), 3);
        neighbours.build(particles.position, cells, parameters.largestRadius(), rows);
        mps::numberDensity(neighbours, parameters.reNumberDensity, rows, particles.numberDensity);
        std::vector<char> surface;
        mps::detectSurface(particles.numberDensity, 0.97, parameters.reference.n0, rows, surface);
        unknown.assign(particles.size(), 0);
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            unknown[i] = particles.type[i] == mps::ParticleType::wall ||
                         (particles.type[i] == mps::ParticleType::fluid && !surface[i]);
        }
        // The mixed source at gamma = 0: -(rho/dt) <div u*>.
        mps::pressurePoissonSource({mps::SourceTerm::mixed, 0.0, 1.0}, particles, neighbours,
                                   unknown, parameters, dt, source);
    }

    std::size_t fluidCount() const { return 7 * 7 * 7; }

    //- (G P)_f, the correction's gradient (symmetric, the dummies at P = 0).
    mps::Vector gradient(std::size_t f) const
    {
        return mps::pressureGradient(f, particles, neighbours[f], parameters,
                                     mps::GradientVariant::symmetric, true);
    }

    //- The unknowns of the system that no fluid particle reaches (gradientMatrix).
    std::vector<std::int32_t> emptyColumns(const mps::PressurePoissonSystem& system) const
    {
        std::vector<std::int32_t> unknownOf(particles.size()), empty;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            unknownOf[i] = system.unknownOf(i);
        }
        mps::gradientMatrix(particles, neighbours, unknownOf, system.unknownCount(), parameters,
                            mps::GradientVariant::symmetric, &empty);
        return empty;
    }

    //- The largest |<div u>| over the unknowns.
    double largestDivergence(const std::vector<mps::Vector>& u) const
    {
        double largest = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (unknown[i])
            {
                largest = std::max(largest, std::abs(mps::divergence(
                                                i, particles.position, u, neighbours[i],
                                                parameters)));
            }
        }
        return largest;
    }

    //- The unknowns' pressures p put on the particles (0 elsewhere), and G p of the system's G
    //  at every particle (0 off the fluid).
    std::vector<mps::Vector> systemGradient(const mps::PressurePoissonSystem& system,
                                            const Eigen::VectorXd& p)
    {
        std::fill(particles.pressure.begin(), particles.pressure.end(), 0.0);
        system.scatter(p, particles.pressure);
        std::vector<mps::Vector> gp(particles.size(), mps::Vector::Zero());
        system.projectionCorrection(p, 3, -1.0, gp); // u -= -1 G p
        return gp;
    }

    //- The projection's settings: gradient, eps, and b = (rho/dt) G^T u* (no density part).
    static mps::ProjectionSettings projection(double eps, mps::GradientVariant variant =
                                                               mps::GradientVariant::symmetric)
    {
        return {variant, eps, rho / dt};
    }

    void assemble(mps::PressurePoissonSystem& system, double eps,
                  mps::GradientVariant variant = mps::GradientVariant::symmetric) const
    {
        system.setUnknowns(unknown);
        const std::vector<double> none(particles.size(), 0.0);
        system.assemble(particles, neighbours, none, parameters,
                        mps::PressureLaplacian::divergenceOfGradient, projection(eps, variant));
    }

    //- Solves A P = b to round-off and puts P on the particles.
    Eigen::VectorXd solve(const mps::PressurePoissonSystem& system)
    {
        Eigen::ConjugateGradient<mps::SparseMatrix, Eigen::Lower | Eigen::Upper> cg;
        cg.setTolerance(1e-14);
        cg.setMaxIterations(20000);
        cg.compute(system.matrix());
        const Eigen::VectorXd p = cg.solve(system.rhs());
        std::fill(particles.pressure.begin(), particles.pressure.end(), 0.0);
        system.scatter(p, particles.pressure);
        return p;
    }

    //- The projection: u = u* - dt/rho G P with the system's own G.
    std::vector<mps::Vector> projected(mps::PressurePoissonSystem& system, double eps,
                                       mps::GradientVariant variant =
                                           mps::GradientVariant::symmetric)
    {
        assemble(system, eps, variant);
        const Eigen::VectorXd p = solve(system);
        std::vector<mps::Vector> u = particles.velocity;
        system.projectionCorrection(p, 3, dt / rho, u);
        return u;
    }
};

//- Twice the fluid's kinetic energy per unit mass before and after a correction, and
//  |u* - u|^2.
struct Kinetic
{
    double star = 0, after = 0, removed = 0;
};

Kinetic kinetic(const Tank& tank, const std::vector<mps::Vector>& uStar,
                const std::vector<mps::Vector>& u)
{
    Kinetic k;
    for (std::size_t f = 0; f < tank.fluidCount(); ++f)
    {
        k.star += uStar[f].squaredNorm();
        k.after += u[f].squaredNorm();
        k.removed += (uStar[f] - u[f]).squaredNorm();
    }
    return k;
}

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
