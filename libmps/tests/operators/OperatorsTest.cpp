// SPDX-License-Identifier: GPL-3.0-or-later
//- On a perfect lattice the MPS operators are exact at interior particles: the number density
//  is n0, the gradient of a linear field is its slope (sum r r w / r^2 = n0/d I by symmetry),
//  and the Laplacian of a quadratic field is its Laplacian (by the definition of lambda).
#include "LatticeFixture.hpp"

#include "operators/laplacian.hpp"
#include "operators/numberDensity.hpp"
#include "operators/pressureGradient.hpp"

#include <gtest/gtest.h>

namespace
{
using mps::Vector;

struct Case
{
    int dimension;
    double reLap;
};

class Operators : public ::testing::TestWithParam<Case>
{
};

TEST_P(Operators, numberDensityIsN0AtInterior)
{
    const auto [d, reLap] = GetParam();
    mps::test::Lattice lattice(d, 6, 0.01, 2.1, 2.1, reLap);
    const auto& nbs = lattice.neighbours[lattice.centre];
    EXPECT_NEAR(mps::numberDensity(nbs, lattice.parameters.reNumberDensity),
                lattice.parameters.reference.n0, 1e-10);
    EXPECT_NEAR(mps::numberDensity(nbs, lattice.parameters.reLaplacian),
                lattice.parameters.reference.n0Laplacian, 1e-10);
}

TEST_P(Operators, gradientOfLinearFieldIsExact)
{
    const auto [d, reLap] = GetParam();
    mps::test::Lattice lattice(d, 6, 0.01, 2.1, reLap, reLap);
    const Vector slope = d == 3 ? Vector(3.0, -2.0, 0.5) : Vector(3.0, -2.0, 0.0);
    auto& p = lattice.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.pressure[i] = 1000.0 + slope.dot(p.position[i]);
    }
    for (const auto variant : {mps::GradientVariant::pMin, mps::GradientVariant::symmetric})
    {
        const Vector gradient = mps::pressureGradient(
            lattice.centre, p, lattice.neighbours[lattice.centre], lattice.parameters, variant);
        EXPECT_NEAR((gradient - slope).norm(), 0.0, 1e-9 * slope.norm())
            << mps::name(variant) << " gradient " << gradient.transpose();
    }
}

TEST_P(Operators, laplacianOfQuadraticFieldIsExact)
{
    const auto [d, reLap] = GetParam();
    mps::test::Lattice lattice(d, 6, 0.01, 2.1, 2.1, reLap);
    const auto& x = lattice.particles.position;
    std::vector<double> phi(x.size()), constant(x.size(), 7.0);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        // lap = 2 + 2*2 (+ 2*3 in 3D); the cross term x*y adds nothing.
        phi[i] = x[i][0] * x[i][0] + 2 * x[i][1] * x[i][1] + 3 * x[i][2] * x[i][2] +
                 x[i][0] * x[i][1] + 4 * x[i][0] - 1;
    }
    const double expected = d == 3 ? 12.0 : 6.0;
    const auto& nbs = lattice.neighbours[lattice.centre];
    EXPECT_NEAR(mps::laplacian(lattice.centre, phi, nbs, lattice.parameters), expected, 1e-9);
    EXPECT_NEAR(mps::laplacian(lattice.centre, constant, nbs, lattice.parameters), 0.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Lattices, Operators,
                         ::testing::Values(Case{2, 2.1}, Case{2, 4.0}, Case{3, 2.1},
                                           Case{3, 4.0}));
} // namespace
