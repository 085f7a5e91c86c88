// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The pressure a dummy particle carries into the pressure gradient, `dummyPressure` in
//  system/mpsSchemes:
//    none         (the default; Koshizuka & Oka 1996, Zhang & Wan 2011) the dummy layers only
//                 complete the number density: they take no part in the pair sums of eq. (7)
//                 and (8), so no dummy ever pushes a fluid particle;
//    nearestWall  each dummy carries the pressure of its nearest wall particle (a zero normal gradient across the wall, the Neumann condition the
//                 zeroFlux pressure equation already assumes) and enters the pair sums of
//                 eq. (7) and (8) as a wall particle does. The corrected gradients keep their
//                 own rules (correctedPressureGradient.hpp).
//  Why: fluid that reaches the dummy layers meets nothing that pushes it back but the
//  collision. In damBreak at L/20 to 2.8 s (2026-12-15, validation/stability/README.md)
//  fluid thrown over the open tank's rim lodged between the side walls' wall row and first
//  dummy row, pushed out by the wall row's pressure (100-450 kPa) and sent back by the
//  collision with the dummies, rattling at 7-24 m/s: the run's energy rose by 0.19 J in bursts.
//  With the dummies carrying the wall's pressure the pushes from inside the solid balance, and
//  the fluid next to a wall has the bulk's complete neighbourhood in eq. (8)
//  (libmps/tests/boundary/DummyPressureTest.cpp).
//
//  Example (system/mpsSchemes)
//      dummyPressure: nearestWall   # none (default) | nearestWall
#include "neighbour/CellList.hpp"
#include "particles/Particles.hpp"

#include <string>
#include <vector>

namespace mps
{
enum class DummyPressure
{
    none,
    nearestWall
};

const std::vector<std::string>& dummyPressureNames();
//- The treatment of a name in dummyPressureNames().
DummyPressure dummyPressure(const std::string& name);

//- nearestWall: every dummy particle takes the pressure of its nearest wall particle within
//  reach (ties: the smaller id, so the result does not depend on the particle order); 0 with
//  none within reach. Wall particles away from the fluid are no unknowns and carry 0, and so do
//  their dummies. Walls and dummies do not move, so each dummy's wall is found once, by id, on
//  the first call (cells: a cell list of the particles as they are, of cell reach >= reach);
//  each call after that is one copy per dummy.
class NearestWallPressure
{
public:
    void assign(Particles& particles, const CellList& cells, Scalar reach);

private:
    void findNearestWalls(const Particles& particles, const CellList& cells, Scalar reach);

    std::vector<Label> nearestWall_; // by dummy id: the id of its wall, -1 for none
    std::vector<std::int64_t> indexOfId_;
};
} // namespace mps
