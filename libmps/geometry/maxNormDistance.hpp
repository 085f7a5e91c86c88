// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Distance in the max norm, d(p, T) = min over q in T of max_i |p_i - q_i|, from a point to a
//  triangle: the half-width of the smallest axis-aligned cube around p that touches T.
//  mpsParticleGen measures wall layers with it rather than with the Euclidean distance because
//  on the cubic lattice it counts lattice planes: a point k planes outside a lattice-aligned
//  face, edge or corner of a box is at distance exactly k l0, so a surface tank reproduces the
//  box generator's layers, square corners included. It bounds the Euclidean distance d2 by
//  d <= d2 <= sqrt(3) d.
#include "core/Types.hpp"

namespace mps
{
Scalar maxNormDistance(const Vector& p, const Vector& a, const Vector& b, const Vector& c);

//- The max-norm distance from p to the plane through a, b, c: |n.(p - a)| / |n|_1, a lower
//  bound of maxNormDistance (infinite for a degenerate triangle).
Scalar maxNormPlaneDistance(const Vector& p, const Vector& a, const Vector& normal);

//- From p to the segment a-b.
Scalar maxNormSegmentDistance(const Vector& p, const Vector& a, const Vector& b);
} // namespace mps
