// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Collision model for close pairs (Koshizuka, Shibata, Kondo & Matsunaga, "Moving Particle
//  Semi-implicit Method", Academic Press 2018, section 2.3): after the explicit step, a fluid
//  particle closer than `distance` l0 to another particle and approaching it exchanges the
//  normal part of their relative velocity as in an inelastic collision of equal masses with
//  coefficient of restitution `restitution`. Walls and dummies do not move, so a fluid particle
//  hitting one takes its own half of the impulse only. The velocity change moves the particle
//  by dt times that change. This stops the pairs that approach within one step from reaching
//  the singular part of w(r) = re/r - 1, where the pressure would blow up.
//
//  Example (system/mpsSchemes)
//      collision:
//          distance: 0.5      # in l0
//          restitution: 0.2
#include "neighbour/NeighbourList.hpp"
#include "particles/Particles.hpp"

#include <vector>

namespace mps
{
struct CollisionSettings
{
    bool enabled = false;
    Scalar distance = 0.5; // in l0
    Scalar restitution = 0.2;
};

//- Applies the collisions to the fluid particles; velocityWork is scratch (size n). Returns the
//  number of colliding pairs seen.
std::size_t collide(Particles& particles, const NeighbourList& neighbours,
                    const CollisionSettings& settings, Scalar l0, Scalar dt,
                    std::vector<Vector>& velocityWork);
} // namespace mps
