// SPDX-License-Identifier: GPL-3.0-or-later
#include "scheme/subParticleScale.hpp"

#include "core/Parallel.hpp"
#include "kernel/weight.hpp"
#include "operators/laplacian.hpp"

#include <cmath>

namespace mps
{
Scalar strainRateMagnitude(std::size_t i, const Particles& particles,
                           std::span<const Neighbour> neighbours, const MpsParameters& parameters)
{
    // The six components of D + D^T, summed pair by pair (not D's nine: S is all that is used).
    const Scalar re = parameters.reGradient;
    Scalar xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
    for (const Neighbour& nb : neighbours)
    {
        if (nb.r >= re || nb.r < minimumDistanceRatio * re)
        {
            continue;
        }
        const Vector dx = particles.position[nb.j] - particles.position[i];
        const Vector du = (weight(nb.r, re) / (nb.r * nb.r)) *
                          (particles.velocity[nb.j] - particles.velocity[i]);
        xx += du.x() * dx.x();
        yy += du.y() * dx.y();
        zz += du.z() * dx.z();
        xy += du.x() * dx.y() + du.y() * dx.x();
        xz += du.x() * dx.z() + du.z() * dx.x();
        yz += du.y() * dx.z() + du.z() * dx.y();
    }
    // S = (d/n0) (sums) / 2 off the diagonal; 2 S:S = 2 (diagonal^2) + 4 (off-diagonal^2).
    const Scalar k = parameters.dimension / parameters.reference.n0Gradient;
    const Scalar diagonal = xx * xx + yy * yy + zz * zz;
    const Scalar offDiagonal = 0.25 * (xy * xy + xz * xz + yz * yz);
    return k * std::sqrt(2.0 * diagonal + 4.0 * offDiagonal);
}

void eddyViscosity(const SubParticleScaleSettings& settings, const Particles& particles,
                   const NeighbourList& neighbours, const std::vector<char>& isFluid,
                   const MpsParameters& parameters, std::vector<Scalar>& nuT)
{
    const Scalar filter = settings.smagorinskyConstant * parameters.l0; // Cs times the spacing
    nuT.resize(particles.size());
    parallelFor(particles.size(), [&](std::size_t i)
    {
        nuT[i] = isFluid[i] ? filter * filter *
                                  strainRateMagnitude(i, particles, neighbours[i], parameters)
                            : 0.0;
    });
}

Vector turbulentViscousAcceleration(std::size_t i, const Particles& particles,
                                    std::span<const Neighbour> neighbours,
                                    const std::vector<char>& isFluid,
                                    const std::vector<Scalar>& nuT,
                                    const MpsParameters& parameters)
{
    return laplacian(i, particles.velocity, neighbours, parameters, [&](std::size_t j)
    {
        const Scalar nuJ = isFluid[j] ? nuT[j] : nuT[i];
        return parameters.nu + 0.5 * (nuT[i] + nuJ);
    });
}
} // namespace mps
