// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Particle shifting (Lind, Xu, Stansby & Rogers 2012, J. Comput. Phys. 231, 1499; first in
//  ISPH by Xu, Stansby & Laurence 2009): after each step, every fluid particle is moved a little
//  down the gradient of the particle concentration, from crowded regions towards sparse ones,
//  so that particles neither cluster along streamlines nor open holes. It is Fick's law,
//
//      dr_i = -D grad C_i,   D = coefficient l0 |u_i| dt,
//
//  with grad C_i in the MPS form of a gradient of the constant C = 1 taken pairwise,
//  grad C_i = 2 d/n0 sum_j w_ij r_ij / |r_ij|^2 (re = re_grad, fluid, wall and dummy
//  neighbours, so fluid is also kept off the walls). It vanishes on a regular lattice. D grows
//  with the particle's own speed as in Lind et al. (their A = coefficient, 1 to 6), so still
//  water is not stirred. A shift is capped at maxShift l0.
//
//  Free-surface particles are not shifted: the concentration there drops because of the
//  surface, not disorder, and shifting would push them out of the fluid (Lind et al. remove
//  the normal part; the normal of a surface particle is the concentration gradient itself, so
//  that leaves nothing to shift). Velocities are not corrected for the shift (second order in
//  the shift for a smooth velocity field).
//
//  Off unless the block is present. Example (system/mpsSchemes)
//      shifting:
//          coefficient: 2     # A in D = A l0 |u| dt; Lind et al. use 1 to 6
//          maxShift: 0.2      # largest shift per step, in l0
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "particles/Particles.hpp"

#include <vector>

namespace mps
{
struct ShiftingSettings
{
    bool enabled = false;
    Scalar coefficient = 2;
    Scalar maxShift = 0.2; // in l0
};

//- grad C_i of one particle (units 1/m).
Vector concentrationGradient(std::size_t i, const Particles& particles,
                             std::span<const Neighbour> neighbours,
                             const MpsParameters& parameters);

//- Shifts the fluid particles with shift[i] that are not on the free surface; the neighbour
//  list must hold current distances. shiftWork is scratch (size n). Returns the largest shift
//  in l0.
Scalar shiftParticles(Particles& particles, const NeighbourList& neighbours,
                      const std::vector<char>& shift, const ShiftingSettings& settings,
                      const MpsParameters& parameters, Scalar dt, std::vector<Vector>& shiftWork);
} // namespace mps
