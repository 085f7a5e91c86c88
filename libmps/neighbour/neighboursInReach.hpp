// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The innermost loop of the neighbour search: of the candidates around particle i (its rows of
//  cells), those j != i with |x_j - x_i|^2 < radius^2, appended in candidate order as {j, r}.
//  About three quarters of the search's time at L/20 (perf) is this loop: some 125 candidates a
//  particle, a third of them in reach.
//
//  Two versions, the same pairs and distances bit for bit: a portable one, and one for
//  processors with AVX-512 that tests eight candidates at once (positions gathered by index,
//  the neighbours packed by a compressed store). Both form r^2 as (dx^2 + dy^2) + dz^2 with
//  separate multiplies and adds (the file is built without fused multiply-adds) and take the
//  correctly rounded square root, so which one runs does not change a result.
#include "neighbour/CellList.hpp"
#include "neighbour/Neighbour.hpp"

namespace mps
{
//- Appends particle i's neighbours among runs to out and returns the new end. out needs room
//  for runs.candidates + neighboursInReachSlack entries (the vector version writes whole
//  groups of eight).
using NeighboursInReach = Neighbour* (*)(const Vector* x, std::uint32_t i, Scalar radius2,
                                         const CandidateRuns& runs, Neighbour* out);

constexpr std::size_t neighboursInReachSlack = 8;

Neighbour* neighboursInReachPortable(const Vector* x, std::uint32_t i, Scalar radius2,
                                     const CandidateRuns& runs, Neighbour* out);

//- Only where avx512Available(): the processor faults on its instructions otherwise.
Neighbour* neighboursInReachAvx512(const Vector* x, std::uint32_t i, Scalar radius2,
                                   const CandidateRuns& runs, Neighbour* out);

bool avx512Available();

//- The vector version where the processor has it (and for fewer than 715 million particles),
//  else the portable one.
NeighboursInReach fastestNeighboursInReach(std::size_t particles);
} // namespace mps
