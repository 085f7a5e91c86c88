// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The region a fluid particle may occupy: the bounding box of the wall and dummy particles,
//  left open against gravity (water thrown up falls back; a tank's open top is no boundary).
//  A fluid particle found outside it has left through an open boundary, or leaked through a
//  wall: it is removed, counted and reported, so that it neither falls for ever (stretching the
//  neighbour grid and the Courant limit) nor hides a leak. The report tells the two apart: a
//  particle that leaves with no wall or dummy particle above it (along -g, within 2 l0) went
//  over the walls' open top, as water thrown over a tank's rim; any other went through a wall
//  or the floor (boundary/openTop.hpp, as the wallPenetration probe's onWallTop).
#include "particles/Particles.hpp"

#include <string>

namespace mps
{
struct Domain
{
    Vector low = Vector::Constant(-1e300);
    Vector high = Vector::Constant(1e300);
    double wallHeight = 0; // extent of the walls along g
    Vector up = Vector::Zero(); // -g / |g|; zero without gravity (no top to go over)
    double reach = 0;           // openTopReach l0: how far around a leaving particle to look

    bool contains(const Vector& x) const
    {
        return (x.array() >= low.array()).all() && (x.array() <= high.array()).all();
    }
    std::string describe() const;
};

//- The wall and dummy particles' bounding box, open along -g; unbounded with no walls.
Domain domainOf(const Particles& particles, const Vector& g, double l0);

//- Fluid particles removed for leaving the domain, and how many of them went over the top.
struct RemovedFluid
{
    std::size_t removed = 0;
    std::size_t overTop = 0; // no wall or dummy particle above them when they left
};

//- Removes the fluid particles outside domain; returns how many, and how many over the top.
RemovedFluid removeParticlesOutside(Particles& particles, const Domain& domain);
} // namespace mps
