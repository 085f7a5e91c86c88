// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- A perfect cubic (or square) lattice of fluid particles with its neighbour list, for checking
//  the operators at an interior particle against analytic values.
#include "kernel/ReferenceValues.hpp"
#include "neighbour/CellList.hpp"
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "particles/Particles.hpp"

namespace mps::test
{
struct Lattice
{
    Particles particles;
    CellList cells;
    NeighbourList neighbours;
    MpsParameters parameters;
    std::size_t centre = 0;

    //- (2 half + 1)^d particles of spacing l0 centred on the origin; radii in units of l0.
    Lattice(int dimension, int half, double l0, double reN, double reGrad, double reLap)
    {
        particles.dimension = dimension;
        const int kHalf = dimension == 3 ? half : 0;
        for (int k = -kHalf; k <= kHalf; ++k)
        {
            for (int j = -half; j <= half; ++j)
            {
                for (int i = -half; i <= half; ++i)
                {
                    if (i == 0 && j == 0 && k == 0)
                    {
                        centre = particles.size();
                    }
                    particles.add(l0 * Vector(i, j, k), ParticleType::fluid);
                }
            }
        }
        parameters.dimension = dimension;
        parameters.l0 = l0;
        parameters.reNumberDensity = reN * l0;
        parameters.reGradient = reGrad * l0;
        parameters.reLaplacian = reLap * l0;
        parameters.reference = referenceValues(dimension, l0, reN * l0, reGrad * l0, reLap * l0);
        cells.build(particles.position, parameters.largestRadius(), dimension);
        neighbours.build(particles.position, cells, parameters.largestRadius(),
                         std::vector<char>(particles.size(), 1));
    }
};
} // namespace mps::test
