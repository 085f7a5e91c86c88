// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Right-hand side of the pressure Poisson equation (SPEC section 3, step 4), chosen by
//  `sourceTerm` in system/mpsSchemes. With A = -<lap> the system reads A P = b and
//    numberDensity   b_i = (rho / dt^2) (n*_i - n0) / n0      (Koshizuka & Oka 1996)
//    mixed           b_i = -(rho / dt) <div u*>_i + gamma (rho / dt^2) (n*_i - n0) / n0
//                    (Tanaka & Masunaga 2010, J. Comput. Phys. 229: 4279-4290): the velocity
//                    divergence drives the pressure and the density error is corrected only
//                    by the small fraction gamma per step, which removes the pressure
//                    oscillation of the pure number-density source.
//  A compressed particle (n* > n0) gets a positive pressure that pushes its neighbours apart.
//  sourceRelaxation scales the whole right-hand side (1 = as written above).
//
//  Example (system/mpsSchemes)
//      sourceTerm: mixed      # numberDensity | mixed
//      mixedGamma: 0.01       # gamma of the mixed source (Tanaka & Masunaga: 0.01 to 0.05)
#include "core/Types.hpp"

#include <string>
#include <vector>

namespace mps
{
const std::vector<std::string>& sourceTermNames();

inline Scalar pressurePoissonSource(Scalar n, Scalar n0, Scalar rho, Scalar dt)
{
    return rho / (dt * dt) * (n - n0) / n0;
}

inline Scalar mixedPressurePoissonSource(Scalar divergence, Scalar n, Scalar n0, Scalar rho,
                                         Scalar dt, Scalar gamma)
{
    return -rho / dt * divergence + gamma * pressurePoissonSource(n, n0, rho, dt);
}
} // namespace mps
