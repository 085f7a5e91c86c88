// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  particles.vtu: a VTK XML unstructured grid (binary, Float64 points, one VTK_VERTEX cell per
//  particle) with point arrays `velocity` (3 components), `pressure`, `numberDensity`, `type`
//  (0 fluid, 1 wall, 2 dummy) and `id`, `unclippedPressure` where the pressure is clipped,
//  `eddyViscosity` (m^2/s) where the sub-particle-scale model is on, and field
//  data `TimeValue` (the time) and `dimension`.
#include "particles/Particles.hpp"

#include <filesystem>

namespace mps
{
struct ParticleState
{
    Particles particles;
    double time = 0;
};

//- Writes atomically (temporary file renamed into place).
void writeParticles(const std::filesystem::path& file, const Particles& particles, double time);

//- Reads a particles.vtu written by writeParticles; an InputError names the file and what is
//  missing or malformed (no file, not a VTU, missing array, wrong component count, bad type).
ParticleState readParticles(const std::filesystem::path& file);
} // namespace mps
