// SPDX-License-Identifier: GPL-3.0-or-later
//- A tank of water at rest for 1 s: the pressure at the floor is hydrostatic, no particle ends
//  below the floor, and the particles stay near their places (issue 2: within 0.2 l0).
//
//  The case is tutorials/stillTank (water 0.15 m deep, 9 x 9 x 15 fluid particles at l0 =
//  0.01 m, steps of 1e-3 s), cut to 1 s. Its schemes (the dam-break tutorials' but for
//  `gradient: correctedFluid`, `correctedRepulsion: none`, `wallPressure: hydrostatic`, the
//  choice for water at rest) meet the bound: measured 2026-12-15, largest displacement 0.025
//  l0 at 1 s (0.027 after 10 s, median 0.001), mean floor pressure 1470.3 Pa (rho g h =
//  1470). What held it: leaving out eq. (7)'s (P_i - Pmin) push, which grows a column's slide
//  along its neighbours on the cubic lattice (operators/correctedPressureGradient.hpp; with the
//  push: 0.53 l0 at 1 s, the columns at the tank's vertical edges). The dam-break tutorials'
//  schemes (eq. 8) do not meet it (1.17 l0 measured): with them the same tank is checked for
//  its floor pressure and against regressions of the drift only; the search below is theirs.
//
//  MPS pressure is noisy from step to step (the paper's "pressure oscillation"), so the floor
//  pressure is its mean over the floor particles and over the second half second.
//
//  The search, with the dam-break schemes unless said (2026-12-14 and 15, the same tank; until
//  the stillTank tutorial it was built on a copy of the damBreak tutorial): particles drift by
//  up to about 1.9 l0 (median 0.6 l0) as the cubic lattice rearranges under the hydrostatic
//  load; with the tutorials' XMPS at the paper's rate per second (xmpsReferenceDeltaT, 0.1 per
//  step of 1e-3 s instead of 0.01): largest 1.19 l0, floor 1,477 Pa (the table below is per
//  step). What was known then (2D tank 19 x 15 in a 0.2 m wide tank, 1 s):
//  - eq. (8): rows 1 and 2 above the floor shear against each other from 0.025 s (pair
//    repulsion on a square lattice is unstable to row shear at re 2.1); max 0.9, median 0.38 l0;
//  - `gradient: corrected` removes that in the bulk (median 0.002 l0 at 0.1 s instead of
//    0.033) but the free-surface corners at the side walls move first (0.25 l0 by 0.1 s, the
//    linear fit across the P = 0 kink of the dry wall above the water); max 0.99, median 0.2;
//  - leaving P = 0 neighbours out of the corrected fit holds the corners (max 0.06 l0 at
//    0.1 s) but the rows near the floor then shear from 0.3 s (max 1.6 l0 at 1 s); without the
//    eq. (7) repulsion, with shifting, an odd-even vertical mode grows instead (max 0.95);
//  - particle shifting, pMin, the source terms, collision, dt, re 3.1/4.0: no effect on it.
//  - the wall rows' PPE (2026-12-15): with the dummies outside the Laplacian and the walls' zero
//    velocity in the divergence, the floor-to-first-row step is 0.48-0.65 rho g l0, not 1.
//    `wallPressure: hydrostatic` (pressure/wallPressure.hpp) makes it 1.004-1.006 and the
//    floor pressure exact with the corrected gradient (WallPressureTest), and the rows near the
//    floor no longer move with it (0.1 s: 0.00 l0 in 2D against 0.02-0.05), but the drift at
//    1 s stays.
//  Largest / median displacement in l0, floor pressure (mean of the middle floor particles at
//  the time, Pa; rho g h = 1470), tutorial schemes with the changes named, dt 1e-3 s:
//      case                                          0.1 s          1 s            floor 1 s
//      2D 19 x 15, tutorial (eq. 8, zeroFlux)        0.35 / 0.033   0.76 / 0.29    1480
//      2D  + wallPressure hydrostatic                0.26 / 0.027   0.98 / 0.39    1506
//      2D  gradient corrected                        0.25 / 0.002   0.81 / 0.24    1455
//      2D  corrected + hydrostatic                   0.25 / 0.002   0.92 / 0.26    1479
//      2D  correctedFluid + hydrostatic              0.004 / 0.001  0.75 / 0.24    1473
//      3D 9 x 9 x 15, tutorial (this test)           0.58 / 0.13    2.09 / 0.65    1465
//      3D  + wallPressure hydrostatic                0.42 / 0.038   1.64 / 0.66    1517
//      3D  gradient corrected                        0.41 / 0.024   1.64 / 0.43    1441
//      3D  corrected + hydrostatic                   0.40 / 0.002   1.71 / 0.43    1458
//      3D  correctedFluid + hydrostatic              0.012 / 0.001  1.01 / 0.36    1459
//    (0.1 s columns from runs writing every 0.1 s, whose time steps end on the writes, so
//    their 1 s figures differ from the test's: 3D tutorial 1.94 / 0.64.) The coarse dam break
//    (DamBreakValidation, front error at T = 1, 2, 3, bound 10 %): tutorial 2.3 / 6.7 / 3.3 %,
//    + hydrostatic 3.3 / 7.1 / 5.1 %, corrected 9.0 / 12.6 / 5.9 %, corrected + hydrostatic
//    9.5 / 11.5 / 6.0 %, correctedFluid + hydrostatic 6.1 / 10.1 / 6.1 %: the tutorials keep
//    eq. (8) and zeroFlux.
//  What limited `corrected` is the free-surface corner at the side walls. The surface particle
//  there has P = 0, so neither the fit nor the (P_i - Pmin) repulsion holds it, and the top
//  wall rows carry 2-4 Pa (3 % of rho g l0) more than the fluid beside them: the dry wall
//  above the water is a P = 0 neighbour in the wall's PPE row where the fluid has an empty
//  (zero-flux) neighbourhood (leaving the dry walls out of the PPE rows did not change it).
//  The fit over the wall turns that into a push off the wall that grows with an e-folding time
//  of about 0.05 s. `correctedFluid` (the fit over fluid only, the repulsion with the dummies)
//  holds the corner to 0.006 l0 for 0.2 s in 2D; then the columns next to the side walls
//  slide against their neighbours (2D: column 1 down, column 2 up, 0.03 l0 at 0.3 s, 0.44 at
//  0.5 s, e-folding about 0.05 s), a shear on which the corrected gradient exerts no force,
//  and the bulk follows (odd-even columns). In 3D the surface particle at the vertical corner
//  of two walls still drifts (0.12 l0 at 0.3 s). The slide is seeded by the tank's first
//  settling (the bulk rises 0.1 mm/s while the repulsion ties column 1 to the wall lattice)
//  and grows the same with re_grad 3.1, re_lap 4.0, HL, mixedGamma 0.05, ECS, without XMPS,
//  shifting or collision, with P < 0 kept or dt 5e-4 s (2D, 1 s: 0.55-0.96 l0, or worse);
//  leaving the walls out of the repulsion as well throws the wall columns up (5.8 l0).
//  The step: this test pins 1e-3 s (StillTankCase.hpp). At the damBreak tutorial's cap of
//  2e-4 s the same tank's floor pressure, mean of 0.5-1 s, is 1577 Pa, 7.3 % above rho g h,
//  outside this test's 5 % (the mixed source's density term, gamma rho / dt^2 (n* - n0) / n0,
//  turns the rearranged lattice's density error into 25 times more pressure); with gamma
//  0.002 +3.7 %, 0.0004 +1.6 %, at the cost of the dam break's front (tutorials/damBreak
//  README, "Time step"). The largest displacement at 1 s is 1.21-1.46 l0 with each of them.
//  With the tutorials' `dummyPressure: nearestWall` (2026-12-15): floor 1469.7 Pa, largest
//  displacement 1.17 l0 at this test's 1e-3 s; 1580.8 Pa (+7.5 %) and 1.23 l0 at 2e-4 s.
//  The same tank (makeCase.py stillTank, 1 s) with `gradient: pMin` (eq. 7) instead of eq. 8:
//  largest 0.84 l0, median 0.20 (eq. 8: 1.17, 0.39), floor 1431 Pa at 1 s; the rows near the
//  floor no longer trade places (eq. 8: rows 1 and 2 swap, 1.0-1.2 l0 each), but the centre
//  column's top sinks 0.8 l0. Neither meets 0.2 l0.
//  The wall lattice (2026-12-15, same tank, 1 s, dt 1e-3 s): the first fluid row stands over
//  floor particles, a place a pair repulsion does not hold; the floor's particles moved half a
//  spacing in x and y (so the row faces hollows; a trial that moved the written particles, not
//  a generator option) keep that row (its median displacement 0.74 -> 0.21 l0 with eq. 8), but
//  the bulk above rearranges all the same (largest 1.17 -> 1.14 l0, median 0.39 -> 0.47);
//  with eq. 7 the top row sinks into the one below (its median 0.51 l0 at 1 s; largest 0.84 ->
//  0.65 l0 with the moved floor). The side walls moved the same way leaked at the tank's edges.
//  With today's other schemes (2026-12-15: dummies' pressure, XMPS per 1e-4 s, surface by
//  distribution, shifting) `gradient: correctedFluid` with `wallPressure: hydrostatic` does far
//  better than in the table above (same tank and step, 1 s): 3D largest 0.011 / 0.095 / 0.531 l0
//  at 0.1 / 0.5 / 1 s, median 0.064 at 1 s, floor probe 1468 Pa (mean of 0.5-1 s), energy rise
//  0.13 mJ; 2D (19 x 15) 0.004 / 0.006 / 0.270, median 0.033. The 3D largest is the fluid column
//  at the tank's vertical edges, rising from 0.65 s (0.53 l0 at 1 s; its pressure at 1 s 40 Pa
//  under its neighbours'), while the edge's top wall particle, at the surface's height, carries
//  16-18 Pa where the face walls' carry 0-2 (at 0.5 and 1 s); the same with `dummyPressure:
//  none`. That edge wall particle is at 0.98 n0 (the corner's extra dummies), an unknown with
//  two fluid neighbours; raising beta to 0.985 does not flag it (the distribution criterion
//  sees walls and dummies above the water as a full neighbourhood). Forcing the whole top wall
//  row to P = 0 (a trial) held the tank better at first (0.002 / 0.067 l0 at 0.1 / 0.5 s) and
//  worse at 1 s (0.71 l0, the columns beside the walls lower down moving). Those wall rows were
//  the seed, not the cause: the edge columns slide neutrally as far as the fit goes (their
//  pressure follows their height) and the (P_i - Pmin) push grows the slide; XMPS over the
//  walls too (their zero velocity in its sum, a trial) holds the tank for 1 s (0.079 l0, but
//  0.39 l0 at 2 s as the bulk settles) by a wall friction that ruins the dam break (column
//  height error 0.58 L against 0.03); without the push the tank holds (the header's top).
#include "StillTankCase.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>


namespace
{
constexpr double l0 = 0.01;
constexpr double depth = 0.15;

struct StillTankResult
{
    double floorPressure;  // mean over 0.5-1 s, Pa
    double largest;        // largest fluid displacement at 1 s, in l0
    long belowFloor;       // fluid particles ending under the floor
};

//- tutorials/stillTank for 1 s, with the schemes (system/mpsSchemes) of `tutorial`.
StillTankResult stillTankWithTheSchemesOf(const std::string& tutorial)
{
    mps::test::CaseFixture tank("stillTank");
    tank.set("system/controlDict", "endTime", "1.0");
    tank.set("system/controlDict", "writeInterval", "1.0");
    std::filesystem::remove(tank.root() / "system/sampleDict");
    if (tutorial != "stillTank")
    {
        std::ifstream in(std::filesystem::path(MPS_SOURCE_DIR) / "tutorials" / tutorial /
                         "system/mpsSchemes");
        std::stringstream schemes;
        schemes << in.rdbuf();
        EXPECT_FALSE(schemes.str().empty()) << tutorial << " has no system/mpsSchemes";
        tank.write("system/mpsSchemes", schemes.str());
    }
    const mps::Particles initial = tank.generate();
    double sum = 0;
    long count = 0;
    const mps::Particles final = tank.runWith([&](const mps::Simulation& simulation)
    {
        if (simulation.time().time() >= 0.5)
        {
            sum += mps::test::floorPressure(simulation.particles());
            ++count;
        }
    });
    StillTankResult result{count > 0 ? sum / count : std::nan(""),
                           mps::test::largestFluidDisplacement(initial, final, l0), 0};
    for (std::size_t i = 0; i < final.size(); ++i)
    {
        result.belowFloor += final.isFluid(i) && final.position[i][2] <= 0.0;
    }
    std::cout << tutorial << " schemes: mean floor pressure over 0.5-1 s " << result.floorPressure
              << " Pa (rho g h = " << 1000 * 9.8 * depth << " Pa), largest displacement "
              << result.largest << " l0 (issue 2: 0.2 l0), below the floor " << result.belowFloor
              << "\n";
    return result;
}

TEST(StillTank, hydrostaticPressureAndParticlesAtRest)
{
    const StillTankResult result = stillTankWithTheSchemesOf("stillTank");
    const double expected = 1000 * 9.8 * depth;
    EXPECT_NEAR(result.floorPressure, expected, 0.05 * expected);
    EXPECT_EQ(result.belowFloor, 0);
    EXPECT_LT(result.largest, 0.2); // issue 2's bound; measured 0.025
}

TEST(StillTank, hydrostaticPressureWithTheDamBreakSchemes)
{
    const StillTankResult result = stillTankWithTheSchemesOf("damBreak");
    const double expected = 1000 * 9.8 * depth;
    EXPECT_NEAR(result.floorPressure, expected, 0.05 * expected);
    EXPECT_EQ(result.belowFloor, 0);
    EXPECT_LT(result.largest, 3.0); // a regression guard on the measured 1.17 l0, not the target
}
} // namespace
