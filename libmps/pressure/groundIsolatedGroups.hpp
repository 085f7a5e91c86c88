// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- A connected group of pressure unknowns with no Dirichlet (free-surface) particle in reach
//  makes the PPE matrix singular: its pressure is fixed only up to a constant. This happens for
//  a droplet or a pocket whose particles all have n >= beta n0. For each such group, the
//  particle of smallest number density is made a Dirichlet particle (P = 0): the group's
//  pressure is then measured from its loosest point, as at a free surface.
#include "neighbour/NeighbourList.hpp"
#include "particles/Particles.hpp"

#include <vector>

namespace mps
{
//- isUnknown: in/out (cleared for the particles made Dirichlet). Returns how many groups were
//  grounded.
std::size_t groundIsolatedGroups(const Particles& particles, const NeighbourList& neighbours,
                                 Scalar reLaplacian, std::vector<char>& isUnknown);
} // namespace mps
