// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The corrected pressure gradient (`gradient: corrected` in system/mpsSchemes):
//
//      <grad P>_i = C_i^-1 1/n0 sum_j (P_j - P_i) w_ij r_ij / |r_ij|^2,
//      C_i        = 1/n0 sum_j w_ij r_ij (x) r_ij / |r_ij|^2,
//
//  the pair sum of eq. (8) with the local moment matrix C_i in place of the constant d/n0
//  (Randles & Libersky 1996; in MPS: Khayyer & Gotoh 2011, J. Comput. Phys. 230, 3093).
//  It is exact for any linear pressure field on any arrangement of neighbours. Why it matters:
//  with eq. (7) or (8) the hydrostatic pressure of a still tank pushes particles sideways as
//  soon as the lattice shears a little, and the shear grows; the corrected form has no such
//  force, so water at rest stays at rest.
//
//  The repulsion part of eq. (7), (P_i - Pmin_i) d/n0 sum_j w_ij r_ij / |r_ij|^2, is added
//  unchanged: it vanishes on a regular lattice, does not affect a linear field's gradient
//  there, and keeps close pairs apart (without it the corrected form clusters particles; a
//  2D still tank blew up at 0.8 s).
//
//  Where C_i is nearly singular (a particle with few neighbours, in spray) the inverse would
//  amplify noise; there the plain eq. (7) form is used, whose pair forces all repel. The test
//  is the smallest eigenvalue of C_i against its value 1/d in a full neighbourhood: on a
//  lattice at re = 2.1 it is 0.5/d on a face, 0.35/d at a 2D corner and 0.29/d at a 3D
//  corner, so one-sided but well-filled neighbourhoods keep the correction.
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "particles/Particles.hpp"

namespace mps
{
//- Below this fraction of the full-neighbourhood eigenvalue 1/d, C_i is not inverted.
constexpr Scalar correctedGradientMinEigenvalueRatio = 0.1;

Vector correctedPressureGradient(std::size_t i, const Particles& particles,
                                 std::span<const Neighbour> neighbours,
                                 const MpsParameters& parameters);
} // namespace mps
