// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- A cube of side^3 fluid particles on a lattice of 0.01 m, each moved by up to 0.1 l0 (seeded),
//  with a free surface all around, and its pressure Poisson system at Laplacian radius
//  reLap l0 (number-density source, rho 1000, dt 1e-3): the PPE the pressure tests solve.
#include "boundary/surfaceDetection.hpp"
#include "kernel/ReferenceValues.hpp"
#include "neighbour/CellList.hpp"
#include "operators/numberDensity.hpp"
#include "pressure/PressurePoissonSystem.hpp"
#include "pressure/groundIsolatedGroups.hpp"
#include "pressure/pressurePoissonSource.hpp"

#include <random>

namespace mps::test
{
struct JitteredBlock
{
    Particles particles;
    MpsParameters parameters;
    PressurePoissonSystem system;
    std::size_t grounded = 0; // isolated groups grounded

    JitteredBlock(int side, double reLap, unsigned seed)
    {
        const double l0 = 0.01;
        std::mt19937 random(seed);
        std::uniform_real_distribution<double> jitter(-0.1 * l0, 0.1 * l0);
        for (int k = 0; k < side; ++k)
            for (int j = 0; j < side; ++j)
                for (int i = 0; i < side; ++i)
                {
                    const Vector x(i * l0 + jitter(random), j * l0 + jitter(random),
                                   k * l0 + jitter(random));
                    particles.add(x, ParticleType::fluid);
                }
        parameters.l0 = l0;
        parameters.reNumberDensity = parameters.reGradient = 2.1 * l0;
        parameters.reLaplacian = reLap * l0;
        parameters.reference = referenceValues(3, l0, 2.1 * l0, 2.1 * l0, reLap * l0);

        CellList cells;
        NeighbourList neighbours;
        const std::vector<char> all(particles.size(), 1);
        cells.build(particles.position, parameters.largestRadius(), 3);
        neighbours.build(particles.position, cells, parameters.largestRadius(), all);
        numberDensity(neighbours, parameters.reNumberDensity, all, particles.numberDensity);
        std::vector<char> surface;
        detectSurface(particles.numberDensity, 0.97, parameters.reference.n0, all, surface);
        std::vector<char> unknown(particles.size());
        std::vector<double> source(particles.size());
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            unknown[i] = !surface[i];
            source[i] = pressurePoissonSource(particles.numberDensity[i], parameters.reference.n0,
                                              1000.0, 1e-3);
        }
        grounded = groundIsolatedGroups(particles, neighbours, parameters.reLaplacian, unknown);
        system.setUnknowns(unknown);
        system.assemble(particles, neighbours, source, parameters);
    }
};
} // namespace mps::test
