// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Right-hand side of the pressure Poisson equation (SPEC section 3, step 4), chosen by
//  `sourceTerm` in system/mpsSchemes. With A = -<lap> the system reads A P = b and
//    numberDensity      b_i = (rho / dt^2) (n*_i - n0) / n0      (Koshizuka & Oka 1996)
//    mixed              b_i = -(rho / dt) <div u*>_i + gamma (rho / dt^2) (n*_i - n0) / n0
//                       (Tanaka & Masunaga 2010, J. Comput. Phys. 229: 4279-4290): the velocity
//                       divergence drives the pressure and the density error is corrected only
//                       by the small fraction gamma per step, which removes the pressure
//                       oscillation of the pure number-density source.
//    higherOrder        b_i = rho / (n0 dt) Dn*_i/Dt                        (HS)
//                       (Khayyer & Gotoh 2009, Coastal Eng. 56: 419-440, eq. 14): the exact
//                       time derivative of the kernel sum (numberDensityRate.hpp) at r*, u*,
//                       in place of the difference (n* - n0) / dt.
//    errorCompensating  b_i = HS + alpha rho / (n0 dt) Dn*_i/Dt + beta (rho / dt^2) (n*_i - n0) / n0
//                       with alpha = |n*_i - n0| / n0 and beta = |dt Dn*_i/Dt| / n0   (ECS)
//                       (Khayyer & Gotoh 2011, J. Comput. Phys. 230: 3093-3118, eq. 26): HS
//                       plus the density error and its rate, each weighted by the size of the
//                       other, so the term vanishes on an exact particle distribution and grows
//                       where the error is large. Khayyer & Gotoh evaluate the two error
//                       terms at the start of the step (n^k); here they use n* and u*, which
//                       the step has already, so ECS needs no second number-density pass.
//  A compressed particle (n* > n0, Dn/Dt > 0) gets a positive pressure that pushes its
//  neighbours apart. sourceRelaxation scales the whole right-hand side (1 = as written above).
//  The number-density rate is computed only for higherOrder and errorCompensating.
//
//  Example (system/mpsSchemes)
//      sourceTerm: mixed      # numberDensity | mixed | higherOrder | errorCompensating
//      mixedGamma: 0.01       # gamma of the mixed source (Tanaka & Masunaga: 0.01 to 0.05)
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "particles/Particles.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace mps
{
enum class SourceTerm
{
    numberDensity,
    mixed,
    higherOrder,
    errorCompensating
};

const std::vector<std::string>& sourceTermNames();
//- The source term of a name in sourceTermNames().
SourceTerm sourceTerm(const std::string& name);

struct SourceTermSettings
{
    SourceTerm term = SourceTerm::numberDensity;
    Scalar mixedGamma = 0.01;
    Scalar relaxation = 1;
};

inline Scalar pressurePoissonSource(Scalar n, Scalar n0, Scalar rho, Scalar dt)
{
    return rho / (dt * dt) * (n - n0) / n0;
}

inline Scalar mixedPressurePoissonSource(Scalar divergence, Scalar n, Scalar n0, Scalar rho,
                                         Scalar dt, Scalar gamma)
{
    return -rho / dt * divergence + gamma * pressurePoissonSource(n, n0, rho, dt);
}

//- HS: rate is Dn/Dt of numberDensityRate.hpp.
inline Scalar higherOrderPressurePoissonSource(Scalar rate, Scalar n0, Scalar rho, Scalar dt)
{
    return rho / (n0 * dt) * rate;
}

//- HS + ECS.
inline Scalar errorCompensatingPressurePoissonSource(Scalar rate, Scalar n, Scalar n0, Scalar rho,
                                                     Scalar dt)
{
    const Scalar alpha = std::abs(n - n0) / n0;
    const Scalar beta = std::abs(dt * rate) / n0;
    return (1 + alpha) * higherOrderPressurePoissonSource(rate, n0, rho, dt) +
           beta * pressurePoissonSource(n, n0, rho, dt);
}

//- source[i] for every particle with isUnknown[i] (others untouched), from the number density
//  at r* (particles.numberDensity) and the velocity u* (particles.velocity).
void pressurePoissonSource(const SourceTermSettings& settings, const Particles& particles,
                           const NeighbourList& neighbours, const std::vector<char>& isUnknown,
                           const MpsParameters& parameters, Scalar dt,
                           std::vector<Scalar>& source);
} // namespace mps
