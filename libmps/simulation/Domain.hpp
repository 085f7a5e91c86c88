// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The region a fluid particle may occupy: the bounding box of the wall and dummy particles,
//  left open against gravity (water thrown up falls back; a tank's open top is no boundary).
//  A fluid particle found outside it has left through an open boundary, or leaked through a
//  wall: it is removed, counted and reported, so that it neither falls for ever (stretching the
//  neighbour grid and the Courant limit) nor hides a leak.
#include "particles/Particles.hpp"

#include <string>

namespace mps
{
struct Domain
{
    Vector low = Vector::Constant(-1e300);
    Vector high = Vector::Constant(1e300);
    double wallHeight = 0; // extent of the walls along g

    bool contains(const Vector& x) const
    {
        return (x.array() >= low.array()).all() && (x.array() <= high.array()).all();
    }
    std::string describe() const;
};

//- The wall and dummy particles' bounding box, open along -g; unbounded with no walls.
Domain domainOf(const Particles& particles, const Vector& g);

//- Removes the fluid particles outside domain; returns how many.
std::size_t removeParticlesOutside(Particles& particles, const Domain& domain);
} // namespace mps
