// SPDX-License-Identifier: GPL-3.0-or-later
//- What the mixed source term (Tanaka & Masunaga 2010; pressure/pressurePoissonSource.hpp) is
//  for: the pressure of water at rest oscillates from step to step with the paper's number-
//  density source and is quiet with the mixed one. The still tank of StillTankValidation
//  (damBreak's schemes, 1e-3 s steps) runs 0.5 s with each; the floor pressure's noise is its
//  standard deviation about a centred 0.05 s moving average (the `p noise` of
//  validation/stability/stabilityMatrix.py), from 0.1 s on.
//
//  Measured (2026-12-15): this test 151 Pa with numberDensity (mean 1488 Pa), 8.8 Pa with
//  mixed, gamma 0.01 (mean 1465 Pa; rho g h = 1470); makeCase.py stillTank to 1 s, its floor
//  probe `bottom`: 286 and 11.9 Pa. Bound: mixed at most a fifth of numberDensity, and its
//  mean within 5 % of rho g h.
#include "StillTankCase.hpp"

#include <cmath>
#include <numeric>

namespace
{
constexpr double window = 0.05; // s, the slow part's moving average
constexpr double dt = 1e-3;     // the still tank's step (StillTankCase.hpp)

struct FloorSeries
{
    std::vector<double> pressure; // one per step from 0.1 s

    double mean() const
    {
        return std::accumulate(pressure.begin(), pressure.end(), 0.0) / pressure.size();
    }

    double noise() const
    {
        const std::size_t half = static_cast<std::size_t>(std::lround(0.5 * window / dt));
        double sum2 = 0;
        std::size_t count = 0;
        for (std::size_t k = half; k + half < pressure.size(); ++k)
        {
            const double slow =
                std::accumulate(pressure.begin() + (k - half), pressure.begin() + (k + half + 1),
                                0.0) /
                (2 * half + 1);
            sum2 += (pressure[k] - slow) * (pressure[k] - slow);
            ++count;
        }
        return std::sqrt(sum2 / count);
    }
};

FloorSeries runStillTank(const std::string& sourceTerm)
{
    mps::test::CaseFixture tank("damBreak");
    mps::test::makeStillTank(tank, "0.5");
    tank.set("system/mpsSchemes", "sourceTerm", sourceTerm);
    tank.generate();
    FloorSeries series;
    tank.runWith([&](const mps::Simulation& simulation)
    {
        if (simulation.time().time() >= 0.1)
        {
            series.pressure.push_back(mps::test::floorPressure(simulation.particles()));
        }
    });
    return series;
}

TEST(MixedSource, quietsTheStillTanksFloorPressure)
{
    const FloorSeries numberDensity = runStillTank("numberDensity");
    const FloorSeries mixed = runStillTank("mixed");
    ASSERT_GT(mixed.pressure.size(), 300u);
    std::cout << "floor pressure noise: numberDensity " << numberDensity.noise() << " Pa (mean "
              << numberDensity.mean() << "), mixed " << mixed.noise() << " Pa (mean "
              << mixed.mean() << "), rho g h = 1470 Pa\n";
    EXPECT_LT(mixed.noise(), 0.2 * numberDensity.noise());
    EXPECT_NEAR(mixed.mean(), 1000 * 9.8 * 0.15, 0.05 * 1000 * 9.8 * 0.15);
}
} // namespace
