// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Reads the physics and numerics of a case into a ready SemiImplicitStep:
//    system/particleGenDict       spacing (l0)
//    system/mpsSchemes            radii, gradient, source term, surface detection, XMPS
//    system/mpsSolution           pressure solver
//    constant/transportProperties rho, nu
//    constant/g                   g
//  Every dictionary but particleGenDict (which belongs to mpsParticleGen) is checked for
//  unknown keys. The reader of each file is a function of its own, so that the test of
//  etc/caseDicts/annotated/* runs exactly what mpsFoam runs.
#include "io/CaseFolder.hpp"
#include "scheme/SemiImplicitStep.hpp"

#include <memory>

namespace mps
{
std::unique_ptr<SemiImplicitStep> makeSemiImplicitStep(const CaseFolder& caseFolder,
                                                       int dimension);

//- system/mpsSchemes, every key checked.
SchemeSettings readSchemes(const Dictionary& mpsSchemes);
//- system/mpsSolution, every key checked.
std::unique_ptr<PressureSolver> readPressureSolver(const Dictionary& mpsSolution);
//- rho and nu of constant/transportProperties into parameters, every key checked.
void readTransportProperties(const Dictionary& transportProperties, MpsParameters& parameters);
//- g of constant/g, every key checked.
Vector readGravity(const Dictionary& g);
} // namespace mps
