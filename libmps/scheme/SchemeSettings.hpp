// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The choices of system/mpsSchemes, read and checked in one place.
//
//  Example (system/mpsSchemes)
//      radius:                  # interaction radii re in units of the spacing l0
//          numberDensity: 2.1   # re_n: number density and free surface
//          gradient: 2.1        # re_grad
//          laplacian: 4.0       # re_lap: viscosity and pressure Poisson equation
//      gradient: pMin           # pMin (eq. 7) | symmetric (eq. 8) | corrected | correctedFluid
//      correctedRepulsion: pMin # pMin | none (corrected gradients only)
//      sourceTerm: numberDensity  # numberDensity | mixed | higherOrder | errorCompensating
//      pressureLaplacian: standard  # standard | higherOrder (HL, higherOrderLaplacian.hpp)
//                                   # | divergenceOfGradient (pressure/divergenceOfGradient.hpp)
//      projectionStabilization: 0   # divergenceOfGradient: share of the standard Laplacian
//      wallPressure: zeroFlux   # zeroFlux | hydrostatic (pressure/wallPressure.hpp)
//      dummyPressure: none      # none | nearestWall (boundary/dummyPressure.hpp)
//      surfaceDetection:
//          type: numberDensity  # numberDensity | neighbourCount | distribution
//          beta: 0.97
//      xmpsEpsilon: 0.01        # XMPS velocity smoothing, eqs. (26)-(28); 0 = plain MPS
//      xmpsReferenceDeltaT: 1.0e-4  # optional: epsilon is per step of this dt (see below)
//      negativePressure: keep   # keep | clip (set P < 0 to 0 before the gradient)
//      viscousTerm: atStart     # atStart | atPredicted: where step 1 takes nu lap u
//                               # (scheme/viscousTerm.hpp)
//      shifting:                # optional: particle shifting (particleShifting.hpp)
//          coefficient: 2
//          maxShift: 0.2
//      subParticleScale:        # optional: eddy viscosity (subParticleScale.hpp)
//          smagorinskyConstant: 0.12
#include "boundary/collision.hpp"
#include "boundary/dummyPressure.hpp"
#include "boundary/surfaceDetection.hpp"
#include "dictionary/Dictionary.hpp"
#include "operators/higherOrderLaplacian.hpp"
#include "operators/pressureGradient.hpp"
#include "pressure/pressurePoissonSource.hpp"
#include "pressure/wallPressure.hpp"
#include "scheme/particleShifting.hpp"
#include "scheme/subParticleScale.hpp"
#include "scheme/viscousTerm.hpp"

#include <string>

namespace mps
{
struct SchemeSettings
{
    Scalar radiusNumberDensity = 2.1; // in l0
    Scalar radiusGradient = 2.1;
    Scalar radiusLaplacian = 4.0;
    GradientVariant gradient = GradientVariant::pMin;
    CorrectedRepulsion correctedRepulsion = CorrectedRepulsion::pMin;
    std::string sourceTerm = "numberDensity";
    Scalar sourceRelaxation = 1; // scales the source term
    Scalar mixedGamma = 0.01;    // density-error weight of the mixed source term
    std::string pressureLaplacian = "standard";
    //- divergenceOfGradient: A = G^T G + this times the standard Laplacian's matrix, which
    //  damps the pressure's checkerboard that G does not see (pressure/divergenceOfGradient.hpp).
    Scalar projectionStabilization = 0;
    WallPressure wallPressure = WallPressure::zeroFlux;
    DummyPressure dummyPressure = DummyPressure::none;
    std::string surfaceDetection = "numberDensity";
    Scalar beta = 0.97;
    Scalar alpha = 0.9; // distribution surface detection: |F| / F_flat
    Scalar sparse = 0;  // distribution: n/n0 at or below which a particle is surface anyway
    Scalar xmpsEpsilon = 0;
    //- XMPS smooths by epsilon per step, so its rate per second is epsilon / dt: the paper's
    //  0.01 at its dt of 1e-4 s is 100 per second, ten times what the same 0.01 gives at a
    //  Courant-limited dt of 1e-3 s. With a reference dt the smoothing of a step of dt is
    //  epsilon dt / xmpsReferenceDeltaT (the paper's rate at any dt), at most
    //  maxXmpsStepEpsilon. 0: epsilon per step, as eqs. (26)-(28) read.
    Scalar xmpsReferenceDeltaT = 0;
    static constexpr Scalar maxXmpsStepEpsilon = 0.5;
    bool clipNegativePressure = false;
    ViscousTerm viscousTerm = ViscousTerm::atStart;
    CollisionSettings collision;
    ShiftingSettings shifting;
    SubParticleScaleSettings subParticleScale;

    static SchemeSettings read(const Dictionary& dict);
    void checkProjection(const Dictionary& dict) const;
    //- The XMPS epsilon of one step of dt.
    Scalar xmpsEpsilonFor(Scalar dt) const;
    SourceTermSettings sourceTermSettings() const;
    //- pressureLaplacian divergenceOfGradient: the PPE is the exact projection.
    bool isProjection() const;

    SurfaceDetectionSettings surfaceDetectionSettings() const;
    //- One line per choice, for the solver's header.
    std::string summary() const;
};
} // namespace mps
