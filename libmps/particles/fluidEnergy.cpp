// SPDX-License-Identifier: GPL-3.0-or-later
#include "particles/fluidEnergy.hpp"

#include "core/Parallel.hpp"

#include <cmath>

namespace mps
{
FluidEnergy fluidEnergy(const Particles& particles, Scalar rho, const Vector& g, Scalar l0)
{
    const Scalar mass = rho * std::pow(l0, particles.dimension);
    const std::size_t n = particles.size();
    // One pass for both sums (the budget evaluates this five times a step).
    const PairSum sums = parallelReduce(n, PairSum{}, [&](std::size_t i)
    {
        return particles.isFluid(i)
                   ? PairSum{particles.velocity[i].squaredNorm(), g.dot(particles.position[i])}
                   : PairSum{};
    }, addPairSums);
    return FluidEnergy{0.5 * mass * sums.first, -mass * sums.second};
}
} // namespace mps
