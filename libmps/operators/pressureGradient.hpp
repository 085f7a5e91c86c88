// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  MPS pressure gradient, two variants chosen by `gradient` in system/mpsSchemes:
//    pMin      Zhang & Wan 2011 eq. (7) (Koshizuka & Oka 1996):
//              <grad P>_i = d/n0 sum_j (P_j - Pmin_i) r_ij w / |r_ij|^2,
//              Pmin_i = min(P_i, min_j P_j): every pair repels, which is stable.
//    symmetric Zhang & Wan 2011 eq. (8): (P_j + P_i) in place of (P_j - Pmin_i); the pair
//              force is antisymmetric, so momentum is conserved.
//    corrected eq. (8)'s pair sum with (P_j - P_i), multiplied by the inverse of the local
//              moment matrix (the corrective matrix of Randles & Libersky 1996, used in MPS
//              by Khayyer & Gotoh 2011, J. Comput. Phys. 230, 3093): exact for a linear
//              pressure on any particle arrangement, so a hydrostatic pressure balances
//              gravity wherever the particles sit (correctedPressureGradient.hpp).
//    correctedFluid  the corrected form fitted over the fluid neighbours only, the wall
//              acting through the pressure equation (use with `wallPressure: hydrostatic`;
//              correctedPressureGradient.hpp).
//  All use re = re_grad and n0 at re_grad, and sum over fluid and wall particles; the dummy
//  particles carry no pressure unless `dummyPressure` gives them one (boundary/dummyPressure.hpp),
//  and then pMin and symmetric sum over them too.
//
//  Example (system/mpsSchemes)
//      gradient: pMin        # pMin | symmetric | corrected | correctedFluid
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "operators/correctedPressureGradient.hpp"
#include "particles/Particles.hpp"

#include <string>
#include <vector>

namespace mps
{
enum class GradientVariant
{
    pMin,
    symmetric,
    corrected,
    correctedFluid
};

const std::vector<std::string>& gradientVariantNames();
GradientVariant gradientVariant(const std::string& name);
const char* name(GradientVariant variant);
//- corrected or correctedFluid: the forms with a moment matrix (correctedPressureGradient.hpp).
bool isCorrected(GradientVariant variant);

//- <grad P>_i of one particle; dummiesCarryPressure: the pair sums of pMin and symmetric take
//  the dummies' pressure as well; repulsion: whether corrected and correctedFluid add eq. (7)'s
//  repulsion (correctedPressureGradient.hpp).
Vector pressureGradient(std::size_t i, const Particles& particles,
                        std::span<const Neighbour> neighbours, const MpsParameters& parameters,
                        GradientVariant variant, bool dummiesCarryPressure = false,
                        CorrectedRepulsion repulsion = CorrectedRepulsion::pMin);
} // namespace mps
