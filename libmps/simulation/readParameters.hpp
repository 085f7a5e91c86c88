// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Reads the physics and numerics of a case into a ready SemiImplicitStep:
//    system/particleGenDict       spacing (l0)
//    system/mpsSchemes            radii, gradient, source term, surface detection, XMPS
//    system/mpsSolution           pressure solver
//    constant/transportProperties rho, nu
//    constant/g                   g
//  Every dictionary but particleGenDict (which belongs to mpsParticleGen) is checked for
//  unknown keys.
#include "io/CaseFolder.hpp"
#include "scheme/SemiImplicitStep.hpp"

#include <memory>

namespace mps
{
std::unique_ptr<SemiImplicitStep> makeSemiImplicitStep(const CaseFolder& caseFolder,
                                                       int dimension);
} // namespace mps
