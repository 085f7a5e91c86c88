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
//  `wallResponse` says what a fluid particle does against the walls and dummies in reach:
//    equalMass  each wall pair as the fluid pairs, as if the wall particle could move: the
//               fluid particle takes half of an equal-mass impulse, so its approach falls to
//               (1 - e)/2 of itself and goes on. Under gravity a droplet at rest on a wall's
//               top row (no pressure holds it: a spray particle has P = 0) keeps sinking
//               between the row's particles, and once level with them no contact has a
//               vertical part left: it falls through the wall.
//    reflect    the wall does not move, so the particle takes the whole impulse: its velocity
//               along the mean normal n of its approaching wall contacts (weighted by
//               reach / r - 1, the nearest counting most) is reversed and scaled by e,
//               u' = u - (1 + e)(u.n) n, once per step, so that several contacts reverse no
//               more than one would and |u'| <= |u|. A particle with approaching contacts
//               whose normals cancel (level with a wall row, n undefined) keeps equalMass.
//  Fluid pairs are the same under both.
//
//  Example (system/mpsSchemes)
//      collision:
//          distance: 0.5      # in l0
//          wallDistance: 0.8  # in l0, fluid against wall and dummy particles
//          restitution: 0.2
//          wallResponse: reflect  # default equalMass
#include "neighbour/NeighbourList.hpp"
#include "particles/Particles.hpp"

#include <string>
#include <vector>

namespace mps
{
//- What a fluid particle does against a wall or dummy particle in reach (the header above).
enum class WallResponse
{
    equalMass,
    reflect
};
const std::vector<std::string>& wallResponseNames();
//- The response of a name in wallResponseNames().
WallResponse wallResponse(const std::string& name);

struct CollisionSettings
{
    bool enabled = false;
    Scalar distance = 0.5;     // in l0, fluid pairs
    Scalar wallDistance = 0.5; // in l0, fluid against wall and dummy particles
    Scalar restitution = 0.2;
    WallResponse wallResponse = WallResponse::equalMass;
};

//- Applies the collisions to the fluid particles; velocityWork is scratch (size n). Only the
//  particles whose velocity a collision changed move: moved[i] says which (size n), so that
//  the neighbour distances need updating only in their pairs. Returns the number of colliding
//  pairs seen.
std::size_t collide(Particles& particles, const NeighbourList& neighbours,
                    const CollisionSettings& settings, Scalar l0, Scalar dt,
                    std::vector<Vector>& velocityWork, std::vector<char>& moved);
} // namespace mps
