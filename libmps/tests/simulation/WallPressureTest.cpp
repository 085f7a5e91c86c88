// SPDX-License-Identifier: GPL-3.0-or-later
//- `wallPressure: hydrostatic` (pressure/wallPressure.hpp) in a 2D tank of water at rest, 19 x 15
//  fluid particles on the floor of three wall layers, with the damBreak schemes: the pressure
//  solved in the first steps is hydrostatic from the free surface down into the floor's wall
//  row, where the default zeroFlux treatment leaves the floor row 35 to 50 % of rho g l0 short.
#include "CaseFixture.hpp"

#include <string>

namespace
{
constexpr double l0 = 0.01;
constexpr double rhoGL0 = 1000 * 9.8 * l0; // the hydrostatic step between two rows, Pa
constexpr int rows = 15;                    // fluid rows y = l0 ... 15 l0, the top one P = 0

struct RowPressures
{
    double floor = 0; // wall row y = 0
    double first = 0; // fluid row y = l0
};

//- Mean pressures of the floor row and the first fluid row over the middle columns (away from
//  the side walls' corners), after `steps` steps of the tank with the given wall treatment.
RowPressures tankAtRest(const std::string& wallPressure, long steps,
                        const std::string& gradient = "symmetric")
{
    mps::test::CaseFixture tank("damBreak");
    tank.write("system/particleGenDict", R"(dimension: 2
spacing: 0.01
walls:
  - name: tank
    type: box
    min: [0, 0]
    max: [0.2, 0.3]
    solid: outside
    layers: 3
    open: [yMax]
fluid:
  - name: water
    type: box
    min: [0, 0]
    max: [0.2, 0.15]
)");
    tank.write("constant/g", "g: [0, -9.8, 0]\n");
    std::filesystem::remove(tank.root() / "system/sampleDict");
    tank.write("system/mpsSchemes",
               tank.read("system/mpsSchemes") + "wallPressure: " + wallPressure + "\n");
    tank.set("system/mpsSchemes", "gradient", gradient);
    // Steps of 1e-3 s, as measured (the damBreak tutorial caps its step at 2e-4 s for its
    // surge front). The first step's pressure depends on dt through the mixed source: its
    // density term, gamma rho / dt^2 (n* - n0) / n0, sees the rows under the free surface
    // about 1 % short of n0 from the start, a suction that grows as 1 / dt^2 while the
    // divergence term does not depend on dt. Floor after one step (2D, measured 2026-12-15):
    // 1485 Pa at dt 1e-3 s, 1451 at 5e-4, 1216 at 2e-4, 376 at 1e-4, 0 at 5e-5 (clipped).
    tank.set("system/controlDict", "deltaT", "1.0e-3");
    tank.generate();
    const mps::Particles p = tank.run(steps);
    RowPressures mean;
    int floorCount = 0, firstCount = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const mps::Vector& x = p.position[i];
        if (x[0] < 0.05 || x[0] > 0.15)
        {
            continue;
        }
        if (p.type[i] == mps::ParticleType::wall && std::abs(x[1]) < 1e-9)
        {
            mean.floor += p.pressure[i];
            ++floorCount;
        }
        else if (p.isFluid(i) && std::abs(x[1] - l0) < 0.25 * l0)
        {
            mean.first += p.pressure[i];
            ++firstCount;
        }
    }
    EXPECT_GT(floorCount, 0);
    EXPECT_GT(firstCount, 0);
    mean.floor /= floorCount;
    mean.first /= firstCount;
    std::cout << wallPressure << ", " << gradient << " gradient, after " << steps << " steps: floor " << mean.floor
              << " Pa, first row " << mean.first << " Pa, step "
              << (mean.floor - mean.first) / rhoGL0 << " rho g l0\n";
    return mean;
}

TEST(WallPressure, hydrostaticFloorRowContinuesTheFluidsHydrostaticPressure)
{
    // The first solve, from particles on the lattice: the pressure equation itself. Measured
    // floor +1.0 % (the top row's P = 0 is imposed at y = 15 l0, its half spacing above is not
    // water), step 1.004 rho g l0.
    const RowPressures first = tankAtRest("hydrostatic", 1);
    EXPECT_NEAR(first.floor, rows * rhoGL0, 0.02 * rows * rhoGL0);
    EXPECT_NEAR(first.floor - first.first, rhoGL0, 0.02 * rhoGL0);
    // 0.1 s on, with the corrected gradient, which is exact for the hydrostatic pressure the
    // walls now continue: measured floor 1471.8 Pa, step 1.006 rho g l0. (With eq. 8 the floor
    // rises to 1615 Pa by then: its pair sum leaves the dummies out, so the first rows settle
    // into the floor until the number density holds them; see wallPressure.hpp.)
    const RowPressures settled = tankAtRest("hydrostatic", 100, "corrected");
    EXPECT_NEAR(settled.floor, rows * rhoGL0, 0.01 * rows * rhoGL0);
    EXPECT_NEAR(settled.floor - settled.first, rhoGL0, 0.02 * rhoGL0);
}

TEST(WallPressure, zeroFluxFloorRowFallsShortOfTheHydrostaticStep)
{
    // What the option corrects. Measured: first solve floor 1342 Pa, step 0.48 rho g l0;
    // after 0.1 s with the corrected gradient floor 1452 Pa, step 0.65 rho g l0.
    const RowPressures first = tankAtRest("zeroFlux", 1);
    EXPECT_LT(first.floor - first.first, 0.8 * rhoGL0);
    const RowPressures settled = tankAtRest("zeroFlux", 100, "corrected");
    EXPECT_LT(settled.floor - settled.first, 0.8 * rhoGL0);
}
} // namespace
