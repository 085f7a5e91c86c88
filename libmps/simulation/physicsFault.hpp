// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Checks of the state after each step that stop a run going wrong before it wastes hours. Each
//  returns a description of what is wrong, the worst particles (id, position, velocity,
//  pressure, number density) and advice, or nothing when the state is sound:
//    - non-finite positions, velocities or pressures, and fluid particles faster than
//      `maxSpeed` (default 10 sqrt(2 |g| H), H the height of the walls: ten times the speed of
//      a free fall from the top of the tank);
//    - a pressure Poisson solve that missed its tolerance by far: a relative residual above
//      `maxPressureResidual` (or not finite). A small miss is only counted: the velocity
//      correction is then off by about the residual's share of the source, harmless once;
//    - fluid particles crowded together: n*/n0 above `maxNumberDensityRatio`. MPS reads
//      n*/n0 as the local density rho*/rho0 and the pressure equation drives it back to 1, so
//      a healthy run stays within a few per cent of it (the free surface lies below 1, which is
//      why only the excess is checked); a ratio of 2 means two particles nearly on top of each
//      other (w = re/r - 1 diverges) or a region squeezed to half its volume, both broken
//      states whose huge pressures then throw particles out.
//  The limits are controlDict keys (etc/caseDicts/annotated/controlDict).
#include "dictionary/Dictionary.hpp"
#include "particles/Particles.hpp"
#include "pressure/PressurePoissonSystem.hpp"
#include "pressure/PressureSolver.hpp"

#include <optional>
#include <string>

namespace mps
{
struct FaultLimits
{
    double maxSpeed = 0;                // m/s; 0: derived from the walls' height
    double maxPressureResidual = 1e-3;  // relative residual |b - A x| / |b|
    double maxNumberDensityRatio = 2.0; // n* / n0
};

//- maxSpeed, maxPressureResidual and maxNumberDensityRatio of controlDict.
FaultLimits readFaultLimits(const Dictionary& controlDict);

//- Non-finite values or fluid faster than maxSpeed. n0: the reference number density, for the
//  worst particles' n*/n0 (as in the two checks below).
std::optional<std::string> physicsFault(const Particles& particles, double n0, double maxSpeed);

//- A solve whose relative residual is above maxResidual or not finite. x is the solution of
//  system (the unknowns' pressures before any clipping); the worst particles are those of the
//  largest residuals |b - A x|_i.
std::optional<std::string> pressureSolveFault(const Particles& particles,
                                              const SolverReport& report,
                                              const PressurePoissonSystem& system,
                                              const Eigen::VectorXd& x, double n0,
                                              double maxResidual);

//- Fluid particles whose number density n (as computed in the step, n*) exceeds maxRatio n0.
std::optional<std::string> numberDensityFault(const Particles& particles, double n0,
                                              double maxRatio);

//- The largest n/n0 of the fluid particles (0 without fluid), for the run's summary.
double maxNumberDensityRatio(const Particles& particles, double n0);
} // namespace mps
