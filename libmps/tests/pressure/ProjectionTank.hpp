// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- The tank the tests of pressureLaplacian divergenceOfGradient (pressure/divergenceOfGradient.hpp)
//  run on: a jittered block of 7^3 fluid particles over a wall layer and two dummy layers that
//  reach 3 l0 past the fluid (their outer ring is out of every fluid particle's reach), a
//  random u* of up to 0.1 m/s, the free surface by number density, and the mixed source at
//  gamma 0; with the helpers to assemble, solve and correct.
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

#include <algorithm>
#include <random>

namespace mps::test
{
inline constexpr double l0 = 0.01, rho = 1000, dt = 1e-3;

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
        std::vector<std::uint32_t> particleOf(system.unknownCount());
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            unknownOf[i] = system.unknownOf(i);
        }
        for (std::size_t k = 0; k < particleOf.size(); ++k)
        {
            particleOf[k] = static_cast<std::uint32_t>(system.particleOf(k));
        }
        mps::gradientMatrix(particles, neighbours, unknownOf, particleOf, parameters,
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

inline Kinetic kinetic(const Tank& tank, const std::vector<mps::Vector>& uStar,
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
} // namespace mps::test
