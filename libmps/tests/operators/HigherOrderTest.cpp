// SPDX-License-Identifier: GPL-3.0-or-later
//- The higher-order operators of Khayyer & Gotoh: the HL Laplacian (higherOrderLaplacian.hpp)
//  is exact for quadratic fields on the lattice, zero for constant and linear ones, and stiffer
//  than the standard one for close pairs; Dn/Dt (numberDensityRate.hpp) is the time derivative
//  of the number density along the particle velocities.
#include "LatticeFixture.hpp"

#include "operators/higherOrderLaplacian.hpp"
#include "operators/numberDensity.hpp"
#include "operators/numberDensityRate.hpp"

#include <gtest/gtest.h>

#include <random>

namespace
{
using mps::Vector;

class HigherOrderLaplacian : public ::testing::TestWithParam<int>
{
};

TEST_P(HigherOrderLaplacian, quadraticConstantAndLinearFieldsOnTheLattice)
{
    const int d = GetParam();
    mps::test::Lattice lattice(d, 6, 0.01, 2.1, 2.1, 2.1);
    const auto a = mps::laplacianCoefficient(mps::PressureLaplacian::higherOrder,
                                             lattice.parameters);
    const auto& x = lattice.particles.position;
    std::vector<double> square(x.size()), constant(x.size(), 7.0), linear(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        square[i] = x[i].squaredNorm(); // lap = 2d
        linear[i] = 3 * x[i].x() - 2 * x[i].y() + 1;
    }
    const auto& nbs = lattice.neighbours[lattice.centre];
    EXPECT_NEAR(mps::laplacian(lattice.centre, square, nbs, a), 2.0 * d, 1e-9);
    EXPECT_NEAR(mps::laplacian(lattice.centre, constant, nbs, a), 0.0, 1e-9);
    EXPECT_NEAR(mps::laplacian(lattice.centre, linear, nbs, a), 0.0, 1e-6);
    // The standard coefficient through the same interface gives the same exact values.
    const auto standard =
        mps::laplacianCoefficient(mps::PressureLaplacian::standard, lattice.parameters);
    EXPECT_NEAR(mps::laplacian(lattice.centre, square, nbs, standard), 2.0 * d, 1e-9);
}

TEST_P(HigherOrderLaplacian, closePairsWeighMore)
{
    mps::test::Lattice lattice(GetParam(), 3, 0.01, 2.1, 2.1, 2.1);
    const double l0 = 0.01;
    const auto hl = mps::laplacianCoefficient(mps::PressureLaplacian::higherOrder,
                                              lattice.parameters);
    const auto standard =
        mps::laplacianCoefficient(mps::PressureLaplacian::standard, lattice.parameters);
    // re/r^3 grows as r^-3 at short range, w = re/r - 1 only as r^-1.
    EXPECT_NEAR(hl(0.5 * l0) / hl(l0), 8.0, 1e-12);
    EXPECT_LT(standard(0.5 * l0) / standard(l0), 3.0);
    EXPECT_EQ(hl(2.1 * l0), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, HigherOrderLaplacian, ::testing::Values(2, 3));

TEST(NumberDensityRate, isTheTimeDerivativeOfTheNumberDensity)
{
    mps::test::Lattice lattice(3, 4, 0.01, 2.1, 2.1, 2.1);
    auto& p = lattice.particles;
    const double re = lattice.parameters.reNumberDensity;
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.1, 0.1);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.position[i] += 0.01 * Vector(jitter(random), jitter(random), jitter(random));
        p.velocity[i] = Vector(jitter(random), jitter(random), jitter(random)) +
                        Vector(2 * p.position[i].y(), -p.position[i].z(), p.position[i].x());
    }
    lattice.neighbours.updateDistances(p.position);
    const std::size_t i = lattice.centre;
    const double rate = mps::numberDensityRate(i, p.position, p.velocity,
                                               lattice.neighbours[i], re);
    // Central difference of n along x + t u at t = +-h.
    const double h = 1e-5;
    const auto nAt = [&](double t)
    {
        double n = 0;
        for (const auto& nb : lattice.neighbours[i])
        {
            n += mps::weight(((p.position[nb.j] + t * p.velocity[nb.j]) -
                              (p.position[i] + t * p.velocity[i])).norm(), re);
        }
        return n;
    };
    const double difference = (nAt(h) - nAt(-h)) / (2 * h);
    EXPECT_NEAR(rate, difference, 1e-5 * std::abs(difference));
    EXPECT_GT(std::abs(difference), 1.0); // the test field does change n
}

TEST(NumberDensityRate, zeroForTranslationNegativeForExpansion)
{
    mps::test::Lattice lattice(2, 4, 0.01, 2.1, 2.1, 2.1);
    auto& p = lattice.particles;
    const double re = lattice.parameters.reNumberDensity;
    const std::size_t i = lattice.centre;
    for (std::size_t k = 0; k < p.size(); ++k)
    {
        p.velocity[k] = Vector(0.3, -0.2, 0);
    }
    EXPECT_NEAR(mps::numberDensityRate(i, p.position, p.velocity, lattice.neighbours[i], re), 0,
                1e-9);
    for (std::size_t k = 0; k < p.size(); ++k)
    {
        p.velocity[k] = 0.5 * p.position[k]; // u = c x: every pair separates at rate c
    }
    // Dn/Dt = -c sum_j re / r_j on the lattice.
    double expected = 0;
    for (const auto& nb : lattice.neighbours[i])
    {
        expected -= nb.r < re ? 0.5 * re / nb.r : 0.0;
    }
    EXPECT_NEAR(mps::numberDensityRate(i, p.position, p.velocity, lattice.neighbours[i], re),
                expected, 1e-9 * std::abs(expected));
    EXPECT_LT(expected, 0);
}
} // namespace
