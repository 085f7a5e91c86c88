// SPDX-License-Identifier: GPL-3.0-or-later
//- Steps 3 and 4: free surface, then the pressure Poisson equation for the fluid and first-layer
//  wall particles inside the fluid, warm-started from the pressure of the last step. The wall's
//  Neumann condition is the `wallPressure` choice (pressure/wallPressure.hpp).
#include "boundary/dummyPressure.hpp"
#include "boundary/surfaceDetection.hpp"
#include "core/Parallel.hpp"
#include "core/wallClock.hpp"
#include "pressure/groundIsolatedGroups.hpp"
#include "pressure/pressurePoissonSource.hpp"
#include "pressure/wallPressure.hpp"
#include "scheme/SemiImplicitStep.hpp"


namespace mps
{
std::size_t SemiImplicitStep::detectSurface(const Particles& particles)
{
    return mps::detectSurface(schemes_.surfaceDetectionSettings(), particles, nearNeighbours(),
                              parameters_, isActive_, isSurface_);
}

StepReport SemiImplicitStep::solvePressure(Particles& particles, Scalar dt, PhaseTimes& times)
{
    double start = wallClock();
    const std::size_t n = particles.size();
    StepReport report;
    report.surfaceParticles = detectSurface(particles);

    isUnknown_.resize(n);
    parallelFor(n, [&](std::size_t i) { isUnknown_[i] = isActive_[i] && !isSurface_[i]; });
    const PressureLaplacian laplacianKind = pressureLaplacian(schemes_.pressureLaplacian);
    if (schemes_.wallPressure == WallPressure::hydrostatic)
    {
        // The source sees u* - dt g (walls 0): the dummies carry gravity's wall flux instead.
        // Swapped in and out, so u* itself is left bit for bit as it was.
        velocityWork_.resize(n);
        parallelFor(n, [&](std::size_t i)
        {
            velocityWork_[i] = isFluid_[i] ? Vector(particles.velocity[i] - dt * parameters_.g)
                                           : particles.velocity[i];
        });
        std::swap(particles.velocity, velocityWork_);
        pressurePoissonSource(schemes_.sourceTermSettings(), particles, nearNeighbours(),
                              isUnknown_, parameters_, dt, source_);
        std::swap(particles.velocity, velocityWork_);
        addHydrostaticWallFlux(particles, neighbours_, isUnknown_, parameters_,
                               laplacianCoefficient(laplacianKind, parameters_), source_);
    }
    else if (schemes_.isProjection())
    {
        // The density part of the mixed source here; the velocity part, (rho/dt) G^T u*, comes
        // with G in the assembly (pressure/divergenceOfGradient.hpp).
        const SourceTermSettings settings{SourceTerm::numberDensity, 0,
                                          schemes_.sourceRelaxation * schemes_.mixedGamma};
        pressurePoissonSource(settings, particles, nearNeighbours(), isUnknown_, parameters_, dt,
                              source_);
    }
    else
    {
        pressurePoissonSource(schemes_.sourceTermSettings(), particles, nearNeighbours(),
                              isUnknown_, parameters_, dt, source_);
    }
    report.groundedGroups =
        groundIsolatedGroups(particles, neighbours_, parameters_.reLaplacian, isUnknown_);
    system_.setUnknowns(isUnknown_);
    system_.assemble(particles, neighbours_, source_, parameters_, laplacianKind,
                     {schemes_.gradient, schemes_.projectionStabilization,
                      schemes_.sourceRelaxation * parameters_.rho / dt});
    report.unknowns = system_.unknownCount();
    // Warm start from the last solution: with the clip, the one before it (the clipped one is
    // further from the next solution near the surface, where P < 0 was set to 0).
    const bool clip = schemes_.clipNegativePressure;
    if (clip && particles.unclippedPressure.size() != n)
    {
        particles.unclippedPressure = particles.pressure; // the first step, or an older file
    }
    std::vector<Scalar>& solution = clip ? particles.unclippedPressure : particles.pressure;
    system_.gather(solution, pressureUnknowns_);
    if (solver_->wantsUnknownIds())
    {
        unknownIds_.resize(system_.unknownCount());
        for (std::size_t k = 0; k < unknownIds_.size(); ++k)
        {
            unknownIds_[k] = particles.id[system_.particleOf(k)];
        }
        solver_->setUnknownIds(unknownIds_);
    }
    times.assembly += wallClock() - start;

    start = wallClock();
    report.solver = solver_->solve(system_.matrix(), system_.rhs(), pressureUnknowns_);
    // Dirichlet and dummy particles: P = 0; unknowns: the solution.
    std::fill(solution.begin(), solution.end(), 0.0);
    system_.scatter(pressureUnknowns_, solution);
    if (clip)
    {
        parallelFor(n, [&](std::size_t i)
                    { particles.pressure[i] = std::max(particles.unclippedPressure[i], 0.0); });
    }
    if (schemes_.dummyPressure == DummyPressure::nearestWall)
    {
        nearestWallPressure_.assign(particles, cells_, parameters_.reGradient);
    }
    times.solve += wallClock() - start;
    return report;
}
} // namespace mps
