// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary/collision.hpp"

#include "core/Parallel.hpp"
#include "core/optionByName.hpp"

namespace mps
{
const std::vector<std::string>& wallResponseNames()
{
    static const std::vector<std::string> names{"equalMass", "reflect"};
    return names;
}

WallResponse wallResponse(const std::string& name)
{
    return optionByName<WallResponse>(wallResponseNames(), name);
}

namespace
{
//- One fluid particle's collisions, from the velocities before any collision (Jacobi style),
//  so that the result does not depend on the order of the particles or on the thread count.
class ParticleCollisions
{
public:
    ParticleCollisions(const Particles& particles, const CollisionSettings& settings, Scalar l0)
        : x_(particles.position), u_(particles.velocity), particles_(particles),
          fluidReach_(settings.distance * l0), wallReach_(settings.wallDistance * l0),
          restitution_(settings.restitution), response_(settings.wallResponse)
    {
    }

    //- The velocity of fluid particle i after its collisions; adds the colliding pairs to count.
    Vector velocityAfter(std::size_t i, std::span<const Neighbour> neighbours,
                         double& count) const
    {
        Vector u = u_[i];
        const bool reflect = response_ == WallResponse::reflect;
        collideEqualMass(i, neighbours, reflect ? Pairs::fluid : Pairs::all, u, count);
        if (reflect)
        {
            u = reflectedOffWalls(i, neighbours, u, count);
        }
        return u;
    }

private:
    bool inReach(const Neighbour& nb) const
    {
        const Scalar reach = particles_.isFluid(nb.j) ? fluidReach_ : wallReach_;
        return nb.r < reach && nb.r > 0;
    }

    Vector normal(std::size_t i, const Neighbour& nb) const { return (x_[nb.j] - x_[i]) / nb.r; }

    enum class Pairs
    {
        all,
        fluid,
        walls // wall and dummy particles
    };

    //- Subtracts from u the equalMass changes of i's pairs of a kind in reach, in the
    //  neighbours' order.
    void collideEqualMass(std::size_t i, std::span<const Neighbour> neighbours, Pairs pairs,
                          Vector& u, double& count) const
    {
        for (const Neighbour& nb : neighbours)
        {
            const bool fluid = particles_.isFluid(nb.j);
            if ((pairs == Pairs::all || fluid == (pairs == Pairs::fluid)) && inReach(nb))
            {
                u -= equalMassChange(i, nb, count);
            }
        }
    }

    //- An inelastic collision of equal masses: i's half of the impulse along the pair's normal.
    Vector equalMassChange(std::size_t i, const Neighbour& nb, double& count) const
    {
        const Vector n = normal(i, nb);
        const Scalar approach = (u_[i] - u_[nb.j]).dot(n);
        if (approach <= 0)
        {
            return Vector::Zero();
        }
        ++count;
        return 0.5 * (1 + restitution_) * approach * n;
    }

    //- reflect: u along the mean normal of the approaching wall contacts, reversed and scaled
    //  by the restitution (the wall does not move); equalMass where that normal is undefined.
    Vector reflectedOffWalls(std::size_t i, std::span<const Neighbour> neighbours, Vector u,
                             double& count) const
    {
        Vector normalSum = Vector::Zero();
        Scalar weightSum = 0;
        double contacts = 0;
        for (const Neighbour& nb : neighbours)
        {
            if (particles_.isFluid(nb.j) || !inReach(nb))
            {
                continue;
            }
            const Vector n = normal(i, nb);
            if (u.dot(n) > 0)
            {
                const Scalar w = wallReach_ / nb.r - 1;
                normalSum += w * n;
                weightSum += w;
                ++contacts;
            }
        }
        if (contacts == 0)
        {
            return u;
        }
        count += contacts;
        // Contacts on opposite sides (level with a wall row): no one direction to reverse.
        if (normalSum.norm() <= 1e-6 * weightSum)
        {
            double counted = 0; // counted above as contacts
            collideEqualMass(i, neighbours, Pairs::walls, u, counted);
            return u;
        }
        const Vector n = normalSum.normalized();
        const Scalar approach = u.dot(n);
        return approach > 0 ? Vector(u - (1 + restitution_) * approach * n) : u;
    }

    const std::vector<Vector>& x_;
    const std::vector<Vector>& u_;
    const Particles& particles_;
    Scalar fluidReach_, wallReach_, restitution_;
    WallResponse response_;
};
} // namespace

std::size_t collide(Particles& particles, const NeighbourList& neighbours,
                    const CollisionSettings& settings, Scalar l0, Scalar dt,
                    std::vector<Vector>& velocityWork, std::vector<char>& moved)
{
    const ParticleCollisions collisions(particles, settings, l0);
    const double pairs = parallelSum(particles.size(), [&](std::size_t i)
    {
        velocityWork[i] = particles.velocity[i];
        double count = 0;
        if (particles.isFluid(i))
        {
            velocityWork[i] = collisions.velocityAfter(i, neighbours[i], count);
        }
        return count;
    });
    moved.resize(particles.size());
    parallelFor(particles.size(), [&](std::size_t i)
    {
        moved[i] = particles.isFluid(i) && velocityWork[i] != particles.velocity[i];
        if (moved[i])
        {
            particles.position[i] += dt * (velocityWork[i] - particles.velocity[i]);
            particles.velocity[i] = velocityWork[i];
        }
    });
    return static_cast<std::size_t>(pairs);
}
} // namespace mps
