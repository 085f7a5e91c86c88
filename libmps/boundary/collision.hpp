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
//  `wallDistance` (in l0, default `distance`) is the reach for fluid-wall and fluid-dummy
//  pairs. On the square lattice of a wall layer with spacing l0 the widest gap is the centre
//  of a square, 1/sqrt(2) = 0.707 l0 from its four corners: a fluid particle crossing the
//  layer there never comes within 0.5 l0 of a wall particle. Once past the layer's plane the
//  wall particles' own repulsion (eq. 8 pushes away from every neighbour carrying pressure,
//  and the dummies carry none) drives it on out of the tank: damBreak3D lost a splash droplet
//  that way (2026-12-15, L/10, at 0.38 s). A wallDistance above 0.707 stops the approach
//  before the plane; fluid next to a wall at rest sits l0 from it, outside the reach.
//
//  Example (system/mpsSchemes)
//      collision:
//          distance: 0.5      # in l0
//          wallDistance: 0.8  # in l0, fluid against wall and dummy particles
//          restitution: 0.2
#include "neighbour/NeighbourList.hpp"
#include "particles/Particles.hpp"

#include <vector>

namespace mps
{
struct CollisionSettings
{
    bool enabled = false;
    Scalar distance = 0.5;     // in l0, fluid pairs
    Scalar wallDistance = 0.5; // in l0, fluid against wall and dummy particles
    Scalar restitution = 0.2;
};

//- Applies the collisions to the fluid particles; velocityWork is scratch (size n). Only the
//  particles whose velocity a collision changed move: moved[i] says which (size n), so that
//  the neighbour distances need updating only in their pairs. Returns the number of colliding
//  pairs seen.
std::size_t collide(Particles& particles, const NeighbourList& neighbours,
                    const CollisionSettings& settings, Scalar l0, Scalar dt,
                    std::vector<Vector>& velocityWork, std::vector<char>& moved);
} // namespace mps
