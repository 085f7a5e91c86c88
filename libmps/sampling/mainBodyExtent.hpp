// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- The far end of the main body of fluid along a direction: fluid particles are binned by
//  their distance s from origin along direction (bins of one spacing l0); walking out from the
//  first bin, the body ends where more than maxGap consecutive bins are empty. Spray and
//  droplets thrown ahead across such a gap are not part of the body. Returns the largest s of a
//  particle in the body (a particle centre, so the initial column gives exactly its width), or
//  0 when no fluid particle is selected.
#include "particles/Particles.hpp"

#include <functional>

namespace mps
{
double mainBodyExtent(const Particles& particles, const Vector& origin, const Vector& direction,
                      double l0, int maxGap,
                      const std::function<bool(const Vector&)>& select);
} // namespace mps
