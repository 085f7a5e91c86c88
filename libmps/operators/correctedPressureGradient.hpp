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
//  there, and keeps close pairs apart (without it, in a first trial with the schemes of then,
//  the corrected form clustered particles and a 2D still tank blew up at 0.8 s;
//  `correctedRepulsion` below).
//
//  `gradient: correctedFluid` sums C_i and the pair sum over the fluid neighbours only, and the
//  repulsion over every neighbour, dummies included. The wall then acts on the fluid through
//  the pressure equation alone (its Neumann condition, pressure/wallPressure.hpp), as in a
//  projection method, where the gradient is taken in the fluid. Why: a wall row's pressure is
//  not the continuation of the fluid's linear pressure wherever the wall is dry or its PPE row
//  differs from the fluid's (the P = 0 wall above the water carries 2-4 Pa into the top wall
//  rows), and the corrected fit turns that into a force on the fluid next to the wall. In the
//  still tank of StillTankValidation with `wallPressure: hydrostatic`, largest displacement at
//  0.1 s 0.40 -> 0.012 l0 and at 1 s 1.71 -> 1.01 l0 (3D; 2D 0.25 -> 0.004 and 0.92 -> 0.75).
//  Without the dummies in the repulsion, the column next to a side wall is pushed into it
//  (their missing push is (P_i - Pmin) d/n0 w r/r^2 of each dummy).
//
//  `correctedRepulsion: none` drops that repulsion: the fit alone. Why: the repulsion is a
//  central pair push of strength P_i - Pmin_i (about 2 rho g l0 in still water), and a central
//  push on a compressed cubic lattice is unstable to shear: when a column of particles slides
//  by delta along its neighbours, the pairs' directions tilt and the push grows along delta
//  (on the 3D lattice at re = 2.1, the slide's stiffness from the neighbours outside the
//  column, sum_j [w/r^2 + r (w/r^2)' e_z^2], is +1.56 / l0^2 for a vertical slide: the push
//  is (P_i - Pmin_i) d/n0 1.56 delta / l0^2, along delta; 0.74 in 2D). In the still tank of
//  StillTankValidation (correctedFluid, wallPressure hydrostatic) the columns at the tank's
//  vertical edges slide up from 0.65 s (largest displacement 0.53 l0 at 1 s); with the
//  repulsion scaled by 0.6 / 0.3 / 0: 0.26 / 0.08 / 0.025 l0, and without it 0.027 l0 after
//  10 s (2D: 0.27 -> 0.005 l0 at 1 s). Close pairs are then kept apart by nothing but the
//  collision model, where it is on (boundary/collision.hpp); in the still tank and the sloshing
//  tank with these schemes no pair comes close (the same figures without collision; nor does
//  the 2D still tank blow up with `corrected`, zeroFlux and no collision, as it did in the
//  trial above: 0.22 l0 at 1 s). Not for violent flow: the damBreak tutorial at L/15 to
//  1 s with correctedFluid, hydrostatic and no repulsion ran its front 0.225 L (RMS) from
//  Martin & Moyce's against 0.107 with eq. (8), and lost 20 fluid particles over the walls
//  against 2.
//
//  Where C_i is nearly singular (a particle with few neighbours, in spray) the inverse would
//  amplify noise; there the plain eq. (7) form is used, whose pair forces all repel. The test
//  is the smallest eigenvalue of C_i against its value 1/d in a full neighbourhood: on a
//  lattice at re = 2.1 it is 0.5/d on a face, 0.35/d at a 2D corner and 0.29/d at a 3D
//  corner, so one-sided but well-filled neighbourhoods keep the correction.
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "particles/Particles.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mps
{
//- Below this fraction of the full-neighbourhood eigenvalue 1/d, C_i is not inverted.
constexpr Scalar correctedGradientMinEigenvalueRatio = 0.1;

//- Which neighbours the moment matrix and the pair sum run over.
enum class CorrectedFit
{
    all,  // fluid and wall (`gradient: corrected`)
    fluid // fluid only; the repulsion over fluid, wall and dummy (`gradient: correctedFluid`)
};

//- Whether eq. (7)'s (P_i - Pmin_i) repulsion is added to the fit (`correctedRepulsion`).
enum class CorrectedRepulsion
{
    pMin, // added (the default)
    none  // the fit alone
};

const std::vector<std::string>& correctedRepulsionNames();
//- The choice of a name in correctedRepulsionNames().
CorrectedRepulsion correctedRepulsion(const std::string& name);

//- Whether the moment matrix C_i (divided by n0) is inverted: its smallest eigenvalue reaches
//  correctedGradientMinEigenvalueRatio of 1/d. In 2D its zz entry is set to 1 first.
bool invertibleMoment(Eigen::Matrix3d& moment, int dimension);

Vector correctedPressureGradient(std::size_t i, const Particles& particles,
                                 std::span<const Neighbour> neighbours,
                                 const MpsParameters& parameters,
                                 CorrectedFit fit = CorrectedFit::all,
                                 CorrectedRepulsion repulsion = CorrectedRepulsion::pMin);
} // namespace mps
