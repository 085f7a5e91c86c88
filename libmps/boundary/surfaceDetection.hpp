// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Free-surface detection, Zhang & Wan 2011 eq. (29): a particle whose number density falls
//  below beta n0 is on the free surface and gets the Dirichlet condition P = 0 in the pressure
//  Poisson equation. The paper uses beta = 0.97 (its range: 0.8 to 0.99).
//
//  Example (system/mpsSchemes)
//      surfaceDetection:
//          type: numberDensity
//          beta: 0.97
#include "core/Types.hpp"

#include <string>
#include <vector>

namespace mps
{
const std::vector<std::string>& surfaceDetectionNames();

//- isSurface[i] = n[i] < beta n0 for particles with candidate[i]; 0 elsewhere. Returns the
//  number of surface particles.
std::size_t detectSurface(const std::vector<Scalar>& n, Scalar beta, Scalar n0,
                          const std::vector<char>& candidate, std::vector<char>& isSurface);
} // namespace mps
