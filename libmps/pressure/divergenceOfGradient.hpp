// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The pressure Poisson equation as an exact projection, `pressureLaplacian:
//  divergenceOfGradient` in system/mpsSchemes. MPS solves <lap P> = rho/dt <div u*> with a
//  Laplacian model of its own (laplacian.hpp), then corrects u* with a gradient model: the
//  divergence of the corrected velocity is not zero, and the correction can hand the fluid more
//  kinetic energy than the prediction took (validation/stability/README.md, Energy). Here the
//  Laplacian is the divergence model applied to the gradient model, so the correction is the
//  orthogonal projection of u* onto the velocities whose MPS divergence vanishes.
//
//  With g_ij = w(r_ij) (r_j - r_i) / |r_ij|^2 and c = d / n0 (re = re_grad, n0 at re_grad),
//      gradient   (G P)_f = c sum_j (P_f + P_j) g_fj        eq. (8), pressureGradient.hpp,
//                                                           with the dummies at P = 0
//      divergence (D u)_i = c sum_j (u_j - u_i) . g_ij      divergence.hpp (walls, dummies: u = 0)
//  Summing by pairs, sum_i P_i (D u)_i = -sum_f u_f . (G P)_f, i.e. D = -G^T over the fluid's
//  velocities and the unknowns' pressures. The equation D u = 0 for u = u* - dt/rho G P reads
//      A P = b,   A = G^T G,   b = -(rho/dt) D u*,
//  which is the mixed source (pressurePoissonSource.hpp) at gamma = 0. A is symmetric positive
//  semi-definite; its stencil reaches 2 re_grad (the fluid particles between two unknowns).
//  Then, with equal masses, |u|^2 = |u*|^2 - (dt/rho)^2 |G P|^2: the correction never adds
//  kinetic energy, and a whole step (viscosity, gravity, the projection, r += dt u) never adds
//  mechanical energy (the README derives it). The density term of the mixed source (gamma > 0)
//  does work of its own: only gamma = 0 carries the bound; shifting and collisions are separate
//  stages.
//
//  G does not see a pressure that alternates from particle to particle (on a lattice, P_j and
//  P_-j cancel in the pair sum), so A is nearly singular: on the 3D dam break at L/10 PCG
//  stops at 2000 iterations a step. `projectionStabilization: eps` adds eps times the standard
//  Laplacian's matrix S (PressurePoissonSystem.hpp), which damps that mode:
//      A = G^T G + eps S.
//  S is symmetric positive semi-definite, so the bound holds for any eps >= 0: the correction
//  takes out (dt/rho)^2 (|G P|^2 + 2 eps P.S P) of |u*|^2. The divergence it leaves,
//  D u = -(dt/rho) eps S P, is small where P is smooth (eps = 0: none).
//
//  Any G linear in P gives such a projection, with the divergence defined as -G^T. With
//  `gradient: corrected` (and `correctedRepulsion: none`) G is the corrected fit,
//      (G P)_f = C_f^-1 / n0 sum_j (P_j - P_f) w r_fj / |r_fj|^2   over fluid and wall j
//  (correctedPressureGradient.hpp; the plain d/n0 where C_f is nearly singular, as eq. 7 is
//  not linear), exact for a linear pressure, so hydrostatics holds wherever the particles sit;
//  its divergence -G^T u = c sum_j (C_j^-1 u_j + C_i^-1 u_i) . w r_ij / |r_ij|^2 is a sum form
//  (not divergence.hpp's). So that the two stay each other's transpose whatever the gradient,
//  the assembly keeps G: b's velocity part is (rho/dt) G^T u* (the mixed source's density part
//  is added, gamma of it), and the correction is u = u* - dt/rho G P with that G
//  (PressurePoissonSystem::projectionCorrection).
//
//  What the projection needs of the rest of the scheme (SchemeSettings refuses the others):
//  gradient symmetric or corrected, sourceTerm mixed, negativePressure keep (clipping P
//  changes G P), wallPressure zeroFlux (the walls' zero velocity in u*) and dummyPressure none
//  (the dummies carry P = 0).
//
//  Measured (validation/stability/README.md, "The exact projection"): at gamma 0 the
//  pressure's cycle raised the energy in no step of any run (sloshing, wet bed, still tank,
//  damBreak), but nothing then holds the volume (floor pressure -6 % at eps 0.01), and the
//  sloshing period is 20 % short with the symmetric G and 35 % long with the corrected one; at
//  2 to 5 times the cost. No tutorial uses it.
//
//  An unknown that no fluid particle reaches within re_grad (a wall particle further out, in
//  reach of the Laplacian radius only) has an empty column of G and acts on nothing: its row
//  is P = 0. Isolated groups are grounded at re_lap (groundIsolatedGroups.hpp), as for the
//  other Laplacians; a group joined to the surface only through the wider stencil then has
//  one P = 0 particle more than it needs, which keeps the bound (a projection onto fewer
//  unknowns).
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "particles/Particles.hpp"
#include "pressure/PressurePoissonSystem.hpp"

#include <cstdint>
#include <vector>

namespace mps
{
//- G: d rows a fluid particle (in particle order, x then y then z), one column an unknown
//  (unknownOf[j] >= 0; particleOf[k] is the particle of unknown k), then one row for each
//  unknown that no fluid particle reaches, with a single 1 on its column so that A = G^T G
//  stays definite (emptyColumns lists those unknowns). variant: symmetric or corrected.
//  fluidOfRow: the fluid particle of each d rows.
SparseMatrix gradientMatrix(const Particles& particles, const NeighbourList& neighbours,
                            const std::vector<std::int32_t>& unknownOf,
                            const std::vector<std::uint32_t>& particleOf,
                            const MpsParameters& parameters, GradientVariant variant,
                            std::vector<std::int32_t>* emptyColumns = nullptr,
                            std::vector<std::uint32_t>* fluidOfRow = nullptr);
} // namespace mps
