// SPDX-License-Identifier: GPL-3.0-or-later
//- Step 1, the explicit part: viscosity and gravity give the temporary velocity u* and the
//  temporary position r* of every fluid particle (Zhang & Wan 2011 section 2.2, steps i-ii),
//  with the viscous term at r^n or at r* (viscousTerm.hpp).
#include "core/Parallel.hpp"
#include "operators/laplacian.hpp"
#include "scheme/SemiImplicitStep.hpp"
#include "scheme/subParticleScale.hpp"

namespace mps
{
//- u* of fluid particle i: u^n + dt (nu lap u^n + g), the Laplacian over its pairs in
//  neighbours_ (wall and dummy particles at u = 0: no-slip), or u^n + dt g without it. With
//  subParticleScale the viscous term is div((nu + nu_t) grad u) (subParticleScale.hpp).
Vector SemiImplicitStep::temporaryVelocity(const Particles& particles, std::size_t i, Scalar dt,
                                           bool viscous) const
{
    Vector viscousAcceleration = Vector::Zero();
    if (viscous && schemes_.subParticleScale.enabled)
    {
        viscousAcceleration = turbulentViscousAcceleration(i, particles, neighbours_[i], isFluid_,
                                                           particles.eddyViscosity, parameters_);
    }
    else if (viscous)
    {
        viscousAcceleration =
            parameters_.nu * laplacian(i, particles.velocity, neighbours_[i], parameters_);
    }
    return particles.velocity[i] + dt * (viscousAcceleration + parameters_.g);
}

//- particles.eddyViscosity: kept with the particles (not in a work array) so that it is
//  reordered with them and written to particles.vtu.
void SemiImplicitStep::updateEddyViscosity(Particles& particles)
{
    if (schemes_.subParticleScale.enabled)
    {
        eddyViscosity(schemes_.subParticleScale, particles, neighbours_, isFluid_, parameters_,
                      particles.eddyViscosity);
    }
}

//- With the viscous term at the start (or none): u* = u^n + dt (nu lap u^n + g) on the pairs
//  at r^n, r* = r^n + dt u*. With it at r*: only the move r* = r^n + dt (u^n + dt g); u stays
//  u^n for addViscousTerm.
void SemiImplicitStep::predict(Particles& particles, Scalar dt)
{
    const std::size_t n = particles.size();
    const bool viscous = viscousAtStart();
    const bool setVelocity = !viscousAtPredicted();
    if (!schemes_.subParticleScale.enabled)
    {
        particles.eddyViscosity.clear(); // a restart's, from a run with the model
    }
    if (viscous)
    {
        updateEddyViscosity(particles);
    }
    copyArray(particles.position, positionOld_);
    velocityWork_.resize(n);
    parallelFor(n, [&](std::size_t i)
    {
        if (!isFluid_[i])
        {
            velocityWork_[i] = Vector::Zero();
            return;
        }
        velocityWork_[i] = temporaryVelocity(particles, i, dt, viscous);
    });
    parallelFor(n, [&](std::size_t i)
    {
        if (isFluid_[i])
        {
            particles.position[i] += dt * velocityWork_[i];
            if (setVelocity)
            {
                particles.velocity[i] = velocityWork_[i];
            }
        }
    });
}

//- viscousTerm atPredicted, after the search at r*: u* = u^n + dt (nu lap u^n + g), the
//  Laplacian over the pairs at r* (neighbours_ holds them, at the largest radius).
void SemiImplicitStep::addViscousTerm(Particles& particles, Scalar dt)
{
    const std::size_t n = particles.size();
    updateEddyViscosity(particles);
    parallelFor(n, [&](std::size_t i)
    {
        if (isFluid_[i])
        {
            velocityWork_[i] = temporaryVelocity(particles, i, dt, true);
        }
    });
    parallelFor(n, [&](std::size_t i)
    {
        if (isFluid_[i])
        {
            particles.velocity[i] = velocityWork_[i];
        }
    });
}
} // namespace mps
