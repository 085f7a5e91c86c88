// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A wall's open end (a tank's rim): fluid with no wall or dummy particle within openTopReach
//  above it, along -g, is over the walls' top rather than in or under a wall. One notion for the
//  wallPenetration probe (onWallTop: resting on the end face) and for the domain's report of
//  removed fluid (left over the top, not through a wall).
#include "core/Types.hpp"

namespace mps
{
//- How far around a fluid particle, in l0, wall and dummy particles are looked for.
constexpr double openTopReach = 2.0;

//- The boundary particle at offset d from a fluid particle (d = x_boundary - x_fluid) lies
//  above it within reach: the fluid is under (or beside and below the top of) a wall.
inline bool boundaryAbove(const Vector& d, const Vector& up, double reach)
{
    return d.dot(up) > 0 && d.norm() < reach;
}
} // namespace mps
