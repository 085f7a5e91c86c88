// SPDX-License-Identifier: GPL-3.0-or-later
//- Particle shifting (scheme/particleShifting.hpp): no shift on a regular lattice, and a
//  disordered block of particles is spread back towards uniform spacing.
#include "../operators/LatticeFixture.hpp"

#include "operators/numberDensity.hpp"
#include "scheme/particleShifting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace
{
using mps::Vector;

constexpr double l0 = 0.01;

void rebuild(mps::test::Lattice& lattice)
{
    auto& p = lattice.particles;
    lattice.cells.build(p.position, lattice.parameters.largestRadius(), p.dimension);
    lattice.neighbours.build(p.position, lattice.cells, lattice.parameters.largestRadius(),
                             std::vector<char>(p.size(), 1));
}

//- Closest pair among the particles with inner[i], in l0.
double closestPair(const mps::test::Lattice& lattice, const std::vector<char>& inner)
{
    double closest = 1e9;
    for (std::size_t i = 0; i < inner.size(); ++i)
    {
        for (const auto& nb : lattice.neighbours[i])
        {
            if (inner[i])
            {
                closest = std::min(closest, nb.r / l0);
            }
        }
    }
    return closest;
}

//- Standard deviation of n / n0 over the particles with inner[i].
double numberDensitySpread(const mps::test::Lattice& lattice, const std::vector<char>& inner)
{
    double sum = 0, sumSquares = 0;
    int count = 0;
    for (std::size_t i = 0; i < inner.size(); ++i)
    {
        if (inner[i])
        {
            const double ratio = mps::numberDensity(lattice.neighbours[i],
                                                    lattice.parameters.reNumberDensity) /
                                 lattice.parameters.reference.n0;
            sum += ratio;
            sumSquares += ratio * ratio;
            ++count;
        }
    }
    const double mean = sum / count;
    return std::sqrt(std::max(0.0, sumSquares / count - mean * mean));
}

class ParticleShifting : public ::testing::TestWithParam<int>
{
};

TEST_P(ParticleShifting, regularLatticeIsNotShifted)
{
    const int d = GetParam();
    mps::test::Lattice lattice(d, 4, l0, 2.1, 2.1, 2.1);
    const Vector gradC = mps::concentrationGradient(
        lattice.centre, lattice.particles, lattice.neighbours[lattice.centre], lattice.parameters);
    // |grad C| is of order 1/l0 for one displaced neighbour; here it is zero to round-off.
    EXPECT_LT(gradC.norm() * l0, 1e-12);
}

TEST_P(ParticleShifting, disorderedParticlesSpreadTowardsUniformSpacing)
{
    const int d = GetParam();
    const int half = d == 2 ? 7 : 4;
    mps::test::Lattice lattice(d, half, l0, 2.1, 2.1, 2.1);
    auto& p = lattice.particles;
    // Inner particles are disordered and shifted; the outer ring of width re stays on the
    // lattice and holds them in, as walls would.
    std::vector<char> inner(p.size(), 0);
    std::mt19937 random(2012);
    std::uniform_real_distribution<double> offset(-0.35, 0.35);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        inner[i] = (p.position[i].cwiseAbs().maxCoeff() / l0) < half - 2.5;
        for (int c = 0; c < d && inner[i]; ++c)
        {
            p.position[i][c] += offset(random) * l0;
        }
        p.velocity[i] = Vector(1.0, 0, 0); // D = A l0 |u| dt needs motion
    }
    rebuild(lattice);
    const double closestBefore = closestPair(lattice, inner);
    const double spreadBefore = numberDensitySpread(lattice, inner);

    const mps::ShiftingSettings settings{true, 2.0, 0.2};
    const double dt = 1e-3; // |u| dt = 0.1 l0
    std::vector<Vector> work;
    for (int step = 0; step < 100; ++step)
    {
        mps::shiftParticles(p, lattice.neighbours, inner, settings, lattice.parameters, dt, work);
        rebuild(lattice);
    }
    const double closestAfter = closestPair(lattice, inner);
    const double spreadAfter = numberDensitySpread(lattice, inner);
    std::cout << d << "D: closest pair " << closestBefore << " -> " << closestAfter
              << " l0, std(n/n0) " << spreadBefore << " -> " << spreadAfter << "\n";
    EXPECT_LT(closestBefore, 0.5);
    EXPECT_GT(closestAfter, 0.8);
    EXPECT_LT(spreadAfter, 0.5 * spreadBefore);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, ParticleShifting, ::testing::Values(2, 3));
} // namespace
