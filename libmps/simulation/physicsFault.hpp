// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Checks of the state after each step that stop a run going wrong before it wastes hours:
//  non-finite positions, velocities or pressures, and fluid particles faster than `maxSpeed`
//  (controlDict; default 10 sqrt(2 |g| H) with H the domain height: ten times the speed of a
//  free fall from the top of the tank). The diagnostic lists the worst particles and advice.
#include "particles/Particles.hpp"

#include <optional>
#include <string>

namespace mps
{
//- A description of what is wrong and where, or nothing when the state is sound.
std::optional<std::string> physicsFault(const Particles& particles, double maxSpeed);
} // namespace mps
