// SPDX-License-Identifier: GPL-3.0-or-later
//- What `pressureLaplacian: divergenceOfGradient` (pressure/divergenceOfGradient.hpp) is for:
//  with an exact projection and the velocity divergence alone as the source (mixedGamma 0), no
//  step raises the fluid's mechanical energy. The sloshing tutorial (2D, l0 = 0.005 m, 1e-3 s
//  steps), 300 steps from its tilted surface, with the energy budget on:
//  - as it is (the corrected gradient, the standard Laplacian, gamma 0.01): the pressure's
//    cycle (predict, collision, correction) raises the energy in some steps, so the check
//    below can fail;
//  - with the symmetric gradient's projection, gamma 0, negative pressure kept, the dummies at
//    P = 0 and no shifting (the stage outside the bound): it rises in no step.
//  Measured (2026-12-15, 14 s on one thread for both): as it is, the pressure's cycle rose in
//  232 of 300 steps (by 0.190 J/m in all, the corrected gradient's energy swing); with the
//  projection in none, and the energy fell by 0.86 J/m (the column settles: nothing restores
//  the number density at gamma 0; validation/stability/README.md, "The exact projection").
//  The bound is exact arithmetic up to the PPE's residual (tolerance 1e-8) and rounding.
#include "CaseFixture.hpp"

#include "particles/fluidEnergy.hpp"

#include <regex>

namespace
{
constexpr long steps = 300;

struct SloshingRun
{
    mps::EnergyBudget budget;
    long steps = 0;
    std::size_t fluidBefore = 0, fluidAfter = 0;
};

SloshingRun runSloshing(bool projection)
{
    mps::test::CaseFixture tank("sloshing");
    tank.write("system/controlDict", tank.read("system/controlDict") + "energyBudget: on\n");
    if (projection)
    {
        tank.set("system/mpsSchemes", "gradient", "symmetric");
        tank.set("system/mpsSchemes", "mixedGamma", "0");
        tank.set("system/mpsSchemes", "negativePressure", "keep");
        tank.set("system/mpsSchemes", "dummyPressure", "none");
        // No shifting: its block and the indented lines under it.
        const std::string schemes = std::regex_replace(
            tank.read("system/mpsSchemes"), std::regex("\nshifting:[^\n]*(\n[ ]+[^\n]*)*"), "");
        tank.write("system/mpsSchemes", schemes + "pressureLaplacian: divergenceOfGradient\n");
    }
    SloshingRun run;
    run.fluidBefore = tank.generate().countByType()[0];
    const mps::Particles final = tank.runWith([&](const mps::Simulation& simulation)
    {
        run.budget = *simulation.energyBudget();
        ++run.steps;
    }, steps);
    run.fluidAfter = final.countByType()[0];
    return run;
}

TEST(ProjectionEnergy, noStepRaisesTheSloshingTanksEnergy)
{
    const SloshingRun standard = runSloshing(false);
    const SloshingRun projection = runSloshing(true);
    ASSERT_EQ(standard.steps, steps);
    ASSERT_EQ(projection.steps, steps);
    std::cout << "pressure cycle raised the energy in " << standard.budget.pressureCycleRisingSteps
              << " of " << steps << " steps as the tutorial is (by "
              << standard.budget.pressureCycleRise << " J/m), in "
              << projection.budget.pressureCycleRisingSteps << " with the projection; energy "
              << "change " << standard.budget.total() << " and " << projection.budget.total()
              << " J/m\n";
    EXPECT_GT(standard.budget.pressureCycleRisingSteps, 0);
    EXPECT_EQ(projection.budget.pressureCycleRisingSteps, 0);
    EXPECT_EQ(projection.budget.risingSteps, 0);
    EXPECT_LT(projection.budget.total(), 0.0);
    EXPECT_EQ(projection.fluidAfter, projection.fluidBefore); // a closed tank: nothing lost
}
} // namespace
