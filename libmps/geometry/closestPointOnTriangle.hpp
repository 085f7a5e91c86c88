// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The point of a triangle nearest to p in the Euclidean norm: the foot of p on the triangle's
//  plane when that foot lies in the triangle, else the nearest point of its three edges (the
//  distance to a convex set is convex, so off the triangle's face its minimum is on the
//  boundary). mpsParticleGen puts a wall particle there when it drops a fluid lattice point
//  that lies too close to a curved wall (SurfaceGeometry.hpp).
#include "core/Types.hpp"

namespace mps
{
Vector closestPointOnTriangle(const Vector& p, const Vector& a, const Vector& b, const Vector& c);

//- The point of the segment a-b nearest to p.
Vector closestPointOnSegment(const Vector& p, const Vector& a, const Vector& b);
} // namespace mps
