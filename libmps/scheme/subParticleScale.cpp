// SPDX-License-Identifier: GPL-3.0-or-later
#include "scheme/subParticleScale.hpp"

#include "core/Parallel.hpp"
#include "kernel/weight.hpp"

#include <Eigen/Core>

#include <cmath>

namespace mps
{
Scalar strainRateMagnitude(std::size_t i, const Particles& particles,
                           std::span<const Neighbour> neighbours, const MpsParameters& parameters)
{
    const Scalar re = parameters.reGradient;
    Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
    for (const Neighbour& nb : neighbours)
    {
        if (nb.r >= re || nb.r < minimumDistanceRatio * re)
        {
            continue;
        }
        const Vector dx = particles.position[nb.j] - particles.position[i];
        const Vector du = particles.velocity[nb.j] - particles.velocity[i];
        D += (weight(nb.r, re) / (nb.r * nb.r)) * du * dx.transpose();
    }
    D *= parameters.dimension / parameters.reference.n0Gradient;
    const Eigen::Matrix3d S = 0.5 * (D + D.transpose());
    return std::sqrt(2.0 * S.squaredNorm());
}

void eddyViscosity(const SubParticleScaleSettings& settings, const Particles& particles,
                   const NeighbourList& neighbours, const std::vector<char>& isFluid,
                   const MpsParameters& parameters, std::vector<Scalar>& nuT)
{
    const Scalar filter = settings.smagorinskyConstant * parameters.l0; // Cs times the spacing
    nuT.assign(particles.size(), 0.0);
    parallelFor(particles.size(), [&](std::size_t i)
    {
        if (isFluid[i])
        {
            nuT[i] = filter * filter * strainRateMagnitude(i, particles, neighbours[i], parameters);
        }
    });
}

Vector turbulentViscousAcceleration(std::size_t i, const Particles& particles,
                                    std::span<const Neighbour> neighbours,
                                    const std::vector<char>& isFluid,
                                    const std::vector<Scalar>& nuT,
                                    const MpsParameters& parameters)
{
    Vector sum = Vector::Zero();
    for (const Neighbour& nb : neighbours)
    {
        const Scalar nuJ = isFluid[nb.j] ? nuT[nb.j] : nuT[i];
        sum += (parameters.nu + 0.5 * (nuT[i] + nuJ)) * weight(nb.r, parameters.reLaplacian) *
               (particles.velocity[nb.j] - particles.velocity[i]);
    }
    return parameters.laplacianFactor() * sum;
}
} // namespace mps
