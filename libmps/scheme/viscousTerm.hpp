// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Where step 1 takes the viscous term nu lap u^n (SPEC section 3), chosen by `viscousTerm` in
//  system/mpsSchemes:
//    atStart      at r^n, as the paper writes step 1: u* = u^n + dt (nu lap u^n + g) and
//                 r* = r^n + dt u*. The Laplacian needs the pairs at r^n: a neighbour search of
//                 its own, about 10 % of a step at L/20 (the lead's profile, 2026-12-22).
//    atPredicted  at r*, on the pairs the pressure step finds there anyway: first the move
//                 r* = r^n + dt (u^n + dt g), then u* = u^n + dt (nu lap u^n + g) with lap over
//                 the pairs at r*. One search a step fewer. lap u^n is taken one step's move
//                 later (a difference of first order in dt, the order of the scheme), and r*
//                 lacks the viscous part of the move, dt^2 nu lap u^n; r^{n+1} = r^n + dt u^{n+1}
//                 has it, as with atStart.
//  With nu = 0 and no eddy viscosity (subParticleScale.hpp) neither searches nor evaluates a
//  Laplacian (a term that is off costs nothing).
#include <string>
#include <vector>

namespace mps
{
enum class ViscousTerm
{
    atStart,
    atPredicted
};
const std::vector<std::string>& viscousTermNames();
//- The choice of a name in viscousTermNames().
ViscousTerm viscousTerm(const std::string& name);
} // namespace mps
