// SPDX-License-Identifier: GPL-3.0-or-later
//- Step 5, the correction (Zhang & Wan 2011 eqs. 24-25): the pressure gradient at r* corrects
//  u* into u^{n+1}; XMPS optionally smooths it (eqs. 26-28); then r^{n+1} = r^n + dt u^{n+1}.
#include "core/Parallel.hpp"
#include "kernel/weight.hpp"
#include "operators/pressureGradient.hpp"
#include "scheme/SemiImplicitStep.hpp"

namespace mps
{
void SemiImplicitStep::correct(Particles& particles, Scalar dt)
{
    const std::size_t n = particles.size();
    if (schemes_.isProjection())
    {
        // The G the pressure equation was built from (pressure/divergenceOfGradient.hpp).
        velocityWork_ = particles.velocity;
        system_.projectionCorrection(pressureUnknowns_, parameters_.dimension,
                                     dt / parameters_.rho, velocityWork_);
    }
    else
    {
        parallelFor(n, [&](std::size_t i)
        {
            if (isFluid_[i])
            {
                velocityWork_[i] = particles.velocity[i] -
                                   dt / parameters_.rho *
                                       pressureGradient(i, particles, nearNeighbours()[i],
                                                        parameters_,
                                                        schemes_.gradient,
                                                        schemes_.dummyPressure ==
                                                            DummyPressure::nearestWall,
                                                        schemes_.correctedRepulsion);
            }
        });
    }
    parallelFor(n, [&](std::size_t i)
    {
        if (isFluid_[i])
        {
            particles.velocity[i] = velocityWork_[i];
        }
    });
    if (schemes_.xmpsEpsilon > 0)
    {
        smoothVelocity(particles, dt);
    }
    parallelFor(n, [&](std::size_t i)
    {
        if (isFluid_[i])
        {
            particles.position[i] = positionOld_[i] + dt * particles.velocity[i];
        }
    });
}

//- XMPS, eq. (27): u_i += eps/n0 sum_j (u_j - u_i) w_ij over fluid neighbours (re = re_n), with
//  eps of this step (per step, or scaled to the step's dt: SchemeSettings::xmpsReferenceDeltaT).
//  Walls are left out on purpose: their zero velocity would act as an extra wall friction of
//  eps per step, which the paper does not describe.
void SemiImplicitStep::smoothVelocity(Particles& particles, Scalar dt)
{
    const Scalar factor = schemes_.xmpsEpsilonFor(dt) / parameters_.reference.n0;
    const Scalar re = parameters_.reNumberDensity;
    parallelFor(particles.size(), [&](std::size_t i)
    {
        if (!isFluid_[i])
        {
            return;
        }
        const Vector ui = particles.velocity[i];
        Vector sum = Vector::Zero();
        for (const Neighbour& nb : nearNeighbours()[i])
        {
            if (nb.r < re && isFluid_[nb.j])
            {
                sum += (particles.velocity[nb.j] - ui) * weight(nb.r, re);
            }
        }
        velocityWork_[i] = ui + factor * sum;
    });
    parallelFor(particles.size(), [&](std::size_t i)
    {
        if (isFluid_[i])
        {
            particles.velocity[i] = velocityWork_[i];
        }
    });
}
} // namespace mps
