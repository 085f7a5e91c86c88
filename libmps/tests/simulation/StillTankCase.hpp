// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- The still tank of StillTankValidation and CorrectedFluidTest: water 0.15 m deep (9 x 9 x 15
//  fluid particles at l0 = 0.01 m) at rest in a 0.1 x 0.1 m tank open at the top, on a copy of
//  the damBreak tutorial (its schemes), without probes, run to endTime with one write there.
#include "CaseFixture.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>

namespace mps::test
{
inline void makeStillTank(CaseFixture& tank, const std::string& endTime)
{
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
    // The still tank's figures (StillTankValidation) were measured with steps of 1e-3 s; the
    // damBreak tutorial's 2e-4 s cap is for its surge front.
    tank.set("system/controlDict", "deltaT", "1.0e-3");
    // ... and the PPE tolerance (the tutorial's is 1e-6 since then; the key sits under pressure:).
    tank.set("system/mpsSolution", "    tolerance", "1.0e-8");
    tank.set("system/controlDict", "endTime", endTime);
    tank.set("system/controlDict", "writeInterval", endTime);
}

//- Mean pressure of the floor's wall particles under the water away from the side walls
//  (0.025 to 0.075 m across), where P = rho g h with h from the floor to the top particle layer.
inline double floorPressure(const Particles& p)
{
    double sum = 0;
    long count = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Vector& x = p.position[i];
        if (p.type[i] == ParticleType::wall && std::abs(x[2]) < 1e-9 && x[0] > 0.025 &&
            x[0] < 0.075 && x[1] > 0.025 && x[1] < 0.075)
        {
            sum += p.pressure[i];
            ++count;
        }
    }
    return count > 0 ? sum / count : std::nan("");
}

//- Largest distance, in units of l0, from a fluid particle's place in initial to its place in
//  final (matched by id).
inline double largestFluidDisplacement(const Particles& initial, const Particles& final, double l0)
{
    std::map<Label, Vector> start;
    for (std::size_t i = 0; i < initial.size(); ++i)
    {
        start[initial.id[i]] = initial.position[i];
    }
    double largest = 0;
    for (std::size_t i = 0; i < final.size(); ++i)
    {
        if (final.isFluid(i))
        {
            largest = std::max(largest, (final.position[i] - start[final.id[i]]).norm() / l0);
        }
    }
    return largest;
}
} // namespace mps::test
