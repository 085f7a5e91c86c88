// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary/collision.hpp"

#include "core/Parallel.hpp"

namespace mps
{
std::size_t collide(Particles& particles, const NeighbourList& neighbours,
                    const CollisionSettings& settings, Scalar l0, Scalar dt,
                    std::vector<Vector>& velocityWork, std::vector<char>& moved)
{
    const Scalar fluidReach = settings.distance * l0;
    const Scalar wallReach = settings.wallDistance * l0;
    const Scalar factor = 0.5 * (1 + settings.restitution);
    const auto& x = particles.position;
    const auto& u = particles.velocity;
    // All impulses are computed from the velocities before any collision (Jacobi style), so
    // the result does not depend on the order of the particles or on the thread count.
    const double pairs = parallelSum(particles.size(), [&](std::size_t i)
    {
        velocityWork[i] = u[i];
        if (!particles.isFluid(i))
        {
            return 0.0;
        }
        double count = 0;
        for (const Neighbour& nb : neighbours[i])
        {
            const Scalar reach = particles.isFluid(nb.j) ? fluidReach : wallReach;
            if (nb.r >= reach || nb.r <= 0)
            {
                continue;
            }
            const Vector normal = (x[nb.j] - x[i]) / nb.r;
            const Scalar approach = (u[i] - u[nb.j]).dot(normal);
            if (approach > 0)
            {
                velocityWork[i] -= factor * approach * normal;
                ++count;
            }
        }
        return count;
    });
    moved.resize(particles.size());
    parallelFor(particles.size(), [&](std::size_t i)
    {
        moved[i] = particles.isFluid(i) && velocityWork[i] != u[i];
        if (moved[i])
        {
            particles.position[i] += dt * (velocityWork[i] - u[i]);
            particles.velocity[i] = velocityWork[i];
        }
    });
    return static_cast<std::size_t>(pairs);
}
} // namespace mps
