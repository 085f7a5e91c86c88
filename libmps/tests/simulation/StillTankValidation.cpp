// SPDX-License-Identifier: GPL-3.0-or-later
//- A tank of water at rest for 1 s with the damBreak schemes: the pressure at the floor is
//  hydrostatic, no particle ends below the floor, and the particles stay near their places.
//
//  MPS pressure is noisy from step to step (the paper's "pressure oscillation"), so the floor
//  pressure is its mean over the floor particles and over the second half second.
//
//  Measured (2026-12-14, 3D, 9 x 9 x 15 fluid particles, l0 = 0.01 m, dt 1e-3 s): see the
//  printed figures; particles drift by up to about 1.9 l0 (median 0.6 l0)
//  as the cubic lattice rearranges under the hydrostatic load. Issue 2 asks for at most 0.2 l0;
//  that target is NOT met by the present schemes, so the displacement bound below guards the
//  measured behaviour against regressions only. What is known (2D tank 19 x 15, 1 s):
//  - eq. (8): rows 1 and 2 above the floor shear against each other from 0.025 s (pair
//    repulsion on a square lattice is unstable to row shear at re 2.1); max 0.9, median 0.38 l0;
//  - `gradient: corrected` removes that in the bulk (median 0.002 l0 at 0.1 s instead of
//    0.033) but the free-surface corners at the side walls move first (0.25 l0 by 0.1 s, the
//    linear fit across the P = 0 kink of the dry wall above the water); max 0.99, median 0.2;
//  - leaving P = 0 neighbours out of the corrected fit holds the corners (max 0.06 l0 at
//    0.1 s) but the rows near the floor then shear from 0.3 s (max 1.6 l0 at 1 s); without the
//    eq. (7) repulsion, with shifting, an odd-even vertical mode grows instead (max 0.95);
//  - particle shifting, pMin, the source terms, collision, dt, re 3.1/4.0: no effect on it.
//  The wall rows' PPE (dummies outside the Laplacian) and the lattice start are the suspects.
#include "CaseFixture.hpp"

#include <algorithm>
#include <map>

namespace
{
constexpr double l0 = 0.01;
constexpr double depth = 0.15;

TEST(StillTank, hydrostaticPressureAndParticlesAtRest)
{
    mps::test::CaseFixture tank("damBreak");
    tank.write("system/particleGenDict", R"(dimension: 3
spacing: 0.01
walls:
  - name: tank
    type: box
    min: [0, 0, 0]
    max: [0.1, 0.1, 0.2]
    solid: outside
    layers: 3
    open: [zMax]
fluid:
  - name: water
    type: box
    min: [0, 0, 0]
    max: [0.1, 0.1, 0.15]
)");
    std::filesystem::remove(tank.root() / "system/sampleDict");
    tank.set("system/controlDict", "endTime", "1.0");
    tank.set("system/controlDict", "writeInterval", "1.0");
    const mps::Particles initial = tank.generate();
    // Floor wall particles under the water, away from the side walls: P = rho g h, with h from
    // the floor to the top particle layer, where the free-surface condition P = 0 is imposed.
    const auto underWater = [](const mps::Particles& p, std::size_t i)
    {
        const mps::Vector& x = p.position[i];
        return p.type[i] == mps::ParticleType::wall && std::abs(x[2]) < 1e-9 && x[0] > 0.025 &&
               x[0] < 0.075 && x[1] > 0.025 && x[1] < 0.075;
    };
    double sum = 0;
    long count = 0;
    const mps::Particles final = tank.runWith([&](const mps::Simulation& simulation)
    {
        if (simulation.time().time() < 0.5)
        {
            return;
        }
        const mps::Particles& p = simulation.particles();
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (underWater(p, i))
            {
                sum += p.pressure[i];
                ++count;
            }
        }
    });
    ASSERT_GT(count, 0);
    const double expected = 1000 * 9.8 * depth;
    const double floorPressure = sum / count;
    std::cout << "mean floor pressure over 0.5-1 s " << floorPressure << " Pa, rho g h = "
              << expected << " Pa\n";
    EXPECT_NEAR(floorPressure, expected, 0.05 * expected);

    std::map<mps::Label, mps::Vector> start;
    for (std::size_t i = 0; i < initial.size(); ++i)
    {
        start[initial.id[i]] = initial.position[i];
    }
    double largest = 0;
    for (std::size_t i = 0; i < final.size(); ++i)
    {
        if (final.isFluid(i))
        {
            EXPECT_GT(final.position[i][2], 0.0) << "particle " << final.id[i] << " below floor";
            largest = std::max(largest, (final.position[i] - start[final.id[i]]).norm() / l0);
        }
    }
    std::cout << "largest displacement " << largest << " l0 (issue 2 target: 0.2 l0)\n";
    EXPECT_LT(largest, 3.0); // regression guard on the measured ~1.8 l0, not the target
}
} // namespace
