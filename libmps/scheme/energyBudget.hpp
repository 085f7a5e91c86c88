// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Where a step moves the fluid's mechanical energy (particles/fluidEnergy.hpp): the change
//  made by each stage of SemiImplicitStep, summed over the run, in J (J/m in 2D). Issue 7's
//  criterion is that the total energy of a closed tank never rises; the budget says which
//  stage raises it. Stages (SemiImplicitStep.hpp):
//      predict     viscosity and gravity, u*, and the move r* = r^n + dt u*
//      collision   the close-pair collisions (collision.hpp), velocity and position
//      correction  the pressure gradient, XMPS and r^{n+1} = r^n + dt u^{n+1}
//      shifting    particle shifting (particleShifting.hpp), position only
//  Gravity's work appears in predict (the fall of r*) and is mostly handed back in correction
//  (the pressure that holds the water up): only their sum over a step has a meaning of its
//  own. Fluid removed for leaving the domain is not a stage and not counted.
//  Off unless `energyBudget: on` in system/controlDict: it costs up to five passes over the
//  particles a step (the energy before the step and after each stage).
#include "core/Types.hpp"

namespace mps
{
struct EnergyBudget
{
    Scalar predict = 0;
    Scalar collision = 0;
    Scalar correction = 0;
    Scalar shifting = 0;
    long risingSteps = 0; // steps whose stages together raised the energy
    Scalar rise = 0;      // the sum of those steps' rises
    //- Which part raised it: the steps in which predict, collision and correction together
    //  (the pressure's cycle, gravity's fall and its hand-back) raised the energy, and the sum
    //  of those rises; the same for shifting.
    long pressureCycleRisingSteps = 0;
    Scalar pressureCycleRise = 0;
    long shiftingRisingSteps = 0;
    Scalar shiftingRise = 0;

    Scalar total() const { return predict + collision + correction + shifting; }
};
} // namespace mps
