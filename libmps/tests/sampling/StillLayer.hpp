// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- A still water layer on a floor, built on the lattice the way mpsParticleGen builds it: fluid
//  at z = l0 .. depth (so `depth` is the true depth), the floor's wall layer at z = 0 and two
//  dummy layers below, with the exact hydrostatic pressure rho g (depth - z) on fluid and wall
//  particles (dummy particles carry 0, as in the solver). The probes' known answers.
#include "particles/Particles.hpp"

namespace mps::test
{
struct StillLayer
{
    static constexpr double l0 = 0.01;
    static constexpr double rho = 1000;
    static constexpr double g = 9.81;
    static constexpr int half = 6;   // x, y in [-half, half] l0
    static constexpr int layers = 10; // depth = layers l0
    double depth = layers * l0;
    Particles particles;

    StillLayer()
    {
        particles.dimension = 3;
        for (int k = -2; k <= layers; ++k)
        {
            for (int j = -half; j <= half; ++j)
            {
                for (int i = -half; i <= half; ++i)
                {
                    const auto type = k > 0 ? ParticleType::fluid
                                            : (k == 0 ? ParticleType::wall : ParticleType::dummy);
                    particles.add(l0 * Vector(i, j, k), type);
                    particles.pressure.back() =
                        type == ParticleType::dummy ? 0.0 : rho * g * (depth - k * l0);
                }
            }
        }
    }
};
} // namespace mps::test
