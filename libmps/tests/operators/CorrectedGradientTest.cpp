// SPDX-License-Identifier: GPL-3.0-or-later
//- The corrected gradient (operators/correctedPressureGradient.hpp) is exact for a linear
//  pressure on a disordered arrangement, where eqs. (7) and (8) are not, and falls back to
//  eq. (7) where the neighbourhood is too sparse to invert the moment matrix. correctedFluid is
//  exact next to a wall whatever the wall's pressure, and its repulsion vanishes there. The
//  repulsion pushes a sliding column further; without it (correctedRepulsion none) the fit is
//  exact on any arrangement.
#include "LatticeFixture.hpp"

#include "operators/pressureGradient.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{
using mps::Vector;

//- Moves every particle of the lattice by up to `amplitude` l0 per coordinate, in a pattern
//  that is odd about the centre (the particle at -x moves by minus the move of the one at x):
//  the moment matrix of the centre is no longer n0/d I, but sum w r / r^2 stays zero, so the
//  repulsion part of eq. (7) vanishes and only the correction is tested. Then it rebuilds the
//  neighbour list and sets P = 1000 + slope . x.
void disorder(mps::test::Lattice& lattice, double amplitude, const Vector& slope)
{
    auto& p = lattice.particles;
    const double l0 = lattice.parameters.l0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Vector k = p.position[i] / l0; // lattice indices
        Vector move(std::sin(k[0] + 2 * k[1] + 3 * k[2]), std::sin(2 * k[0] - k[1] + k[2]),
                    std::sin(k[0] + k[1] - 2 * k[2]));
        if (p.dimension == 2)
        {
            move[2] = 0;
        }
        p.position[i] += amplitude * l0 * move;
        p.pressure[i] = 1000.0 + slope.dot(p.position[i]);
    }
    const auto& parameters = lattice.parameters;
    lattice.cells.build(p.position, parameters.largestRadius(), parameters.dimension);
    lattice.neighbours.build(p.position, lattice.cells, parameters.largestRadius(),
                             std::vector<char>(p.size(), 1));
}

class CorrectedGradient : public ::testing::TestWithParam<int>
{
};

TEST_P(CorrectedGradient, exactForLinearFieldOnDisorderedParticles)
{
    const int d = GetParam();
    mps::test::Lattice lattice(d, 5, 0.01, 2.1, 2.1, 2.1);
    const Vector slope = d == 3 ? Vector(3.0e3, -2.0e3, 9.8e3) : Vector(3.0e3, 9.8e3, 0.0);
    disorder(lattice, 0.2, slope);
    const auto& nbs = lattice.neighbours[lattice.centre];
    const auto gradient = [&](mps::GradientVariant variant)
    { return mps::pressureGradient(lattice.centre, lattice.particles, nbs, lattice.parameters,
                                   variant); };
    const Vector corrected = gradient(mps::GradientVariant::corrected);
    EXPECT_LT((corrected - slope).norm(), 1e-9 * slope.norm()) << corrected.transpose();
    // The uncorrected forms are off by several per cent here: the correction is what makes
    // the difference, not the test arrangement.
    const Vector symmetricError = gradient(mps::GradientVariant::symmetric) - slope;
    EXPECT_GT(symmetricError.norm(), 0.01 * slope.norm());
}

TEST_P(CorrectedGradient, sparseNeighbourhoodFallsBackToPMin)
{
    // A particle at the end of a row of three (spray): the moment matrix has rank 1 and cannot
    // be inverted, so the gradient is eq. (7)'s.
    const int d = GetParam();
    mps::test::Lattice lattice(d, 0, 0.01, 2.1, 2.1, 2.1);
    auto& p = lattice.particles;
    p.add(Vector(0.01, 0, 0), mps::ParticleType::fluid);
    p.add(Vector(0.02, 0, 0), mps::ParticleType::fluid);
    p.pressure = {500.0, 800.0, 650.0};
    const auto& parameters = lattice.parameters;
    lattice.cells.build(p.position, parameters.largestRadius(), d);
    lattice.neighbours.build(p.position, lattice.cells, parameters.largestRadius(),
                             std::vector<char>(p.size(), 1));
    const auto& nbs = lattice.neighbours[0];
    ASSERT_EQ(nbs.size(), 2u);
    const Vector corrected = mps::pressureGradient(0, p, nbs, parameters,
                                                   mps::GradientVariant::corrected);
    const Vector pMin = mps::pressureGradient(0, p, nbs, parameters,
                                              mps::GradientVariant::pMin);
    EXPECT_GT(pMin.norm(), 0.0);
    EXPECT_LT((corrected - pMin).norm(), 1e-12 * pMin.norm());
}

//- The lattice with its rows below the centre's as a floor: the row just below wall, the two
//  under it dummy (the tank's three layers), the rest fluid; P = 1000 + slope . x everywhere,
//  plus `wallOffset` on the wall row. Returns the index of the fluid particle just above the
//  wall row, the first fluid row.
std::size_t onAFloor(mps::test::Lattice& lattice, const Vector& slope, double wallOffset)
{
    auto& p = lattice.particles;
    const double l0 = lattice.parameters.l0;
    const int up = p.dimension - 1;
    std::size_t first = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const long row = std::lround(p.position[i][up] / l0);
        p.type[i] = row > -1 ? mps::ParticleType::fluid
                    : row == -1 ? mps::ParticleType::wall : mps::ParticleType::dummy;
        p.pressure[i] = 1000.0 + slope.dot(p.position[i]) +
                        (p.type[i] == mps::ParticleType::wall ? wallOffset : 0.0);
        first = row == 0 && p.position[i].norm() < 1e-9 ? i : first;
    }
    return first;
}

//- The pressure gradient at the fluid particle on the floor (onAFloor) of a lattice at re 2.1,
//  fitted over the fluid alone (correctedFluid) and over fluid and wall (corrected).
struct FloorGradients
{
    Vector fluid, all;
};

FloorGradients floorGradients(int d, const Vector& slope, double wallOffset)
{
    mps::test::Lattice lattice(d, 4, 0.01, 2.1, 2.1, 2.1);
    const std::size_t i = onAFloor(lattice, slope, wallOffset);
    const auto gradient = [&](mps::GradientVariant variant)
    {
        return mps::pressureGradient(i, lattice.particles, lattice.neighbours[i],
                                     lattice.parameters, variant);
    };
    return {gradient(mps::GradientVariant::correctedFluid),
            gradient(mps::GradientVariant::corrected)};
}

TEST_P(CorrectedGradient, fluidFitIsExactNextToAWallWhateverTheWallPressure)
{
    // correctedFluid takes the gradient from the fluid alone: a wall row 50 Pa off the fluid's
    // linear pressure changes nothing, where the fit over fluid and wall is pulled by it.
    const int d = GetParam();
    const Vector slope = d == 3 ? Vector(3.0e3, -2.0e3, -9.8e3) : Vector(3.0e3, -9.8e3, 0.0);
    const FloorGradients g = floorGradients(d, slope, 50.0);
    EXPECT_LT((g.fluid - slope).norm(), 1e-9 * slope.norm()) << g.fluid.transpose();
    // Measured: the vertical component 24 % too steep (2D and 3D).
    EXPECT_GT((g.all - slope).norm(), 0.05 * slope.norm()) << g.all.transpose();
}

TEST_P(CorrectedGradient, fluidFitRepulsionVanishesOnALatticeAgainstAWall)
{
    // A consistent wall (no offset): the fluid fit is exact and its repulsion, summed with the
    // dummies, is zero. The fit over fluid and wall is exact too, but its repulsion leaves the
    // dummies out, so (P_i - Pmin) pushes the first row off the floor: the check can tell.
    const int d = GetParam();
    const Vector slope = d == 3 ? Vector(0.0, 0.0, -9.8e3) : Vector(0.0, -9.8e3, 0.0);
    const FloorGradients g = floorGradients(d, slope, 0.0);
    EXPECT_LT((g.fluid - slope).norm(), 1e-9 * slope.norm()) << g.fluid.transpose();
    // Measured: 1.5 % (2D) and 1.0 % (3D) short of rho g: the first row sinks.
    EXPECT_GT((g.all - slope).norm(), 0.005 * slope.norm()) << g.all.transpose();
}

//- Slides the lattice's centre column (the particles above and below the centre) by `delta`
//  l0 upwards, sets the hydrostatic P = 1000 - rho g z at every particle's place and rebuilds
//  the neighbour list: a column sliding along its neighbours, as the still tank's edge columns
//  do, with the pressure that follows it.
void slideCentreColumn(mps::test::Lattice& lattice, double delta)
{
    auto& p = lattice.particles;
    const double l0 = lattice.parameters.l0;
    const int up = p.dimension - 1;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        Vector across = p.position[i];
        across[up] = 0;
        if (across.norm() < 1e-9)
        {
            p.position[i][up] += delta * l0;
        }
        p.pressure[i] = 1000.0 - 1000.0 * 9.8 * p.position[i][up];
    }
    const auto& parameters = lattice.parameters;
    lattice.cells.build(p.position, parameters.largestRadius(), parameters.dimension);
    lattice.neighbours.build(p.position, lattice.cells, parameters.largestRadius(),
                             std::vector<char>(p.size(), 1));
}

TEST_P(CorrectedGradient, repulsionPushesASlidingColumnFurtherAndNoneDoesNot)
{
    // correctedRepulsion: the (P_i - Pmin_i) push of eq. (7) is central, and on a cubic lattice
    // a central push grows a column's slide along its neighbours (correctedPressureGradient.hpp).
    // Without it the fit alone is exact for the hydrostatic pressure, so gravity and pressure
    // balance at the slid place: no force to move the column on, none to bring it back.
    const int d = GetParam();
    mps::test::Lattice lattice(d, 4, 0.01, 2.1, 2.1, 2.1);
    const double delta = 0.05;
    slideCentreColumn(lattice, delta);
    const int up = d - 1;
    const auto upwardAcceleration = [&](mps::GradientVariant variant,
                                        mps::CorrectedRepulsion repulsion)
    {
        const Vector gradient = mps::pressureGradient(
            lattice.centre, lattice.particles, lattice.neighbours[lattice.centre],
            lattice.parameters, variant, false, repulsion);
        return -gradient[up] / 1000.0 - 9.8;
    };
    for (const auto variant : {mps::GradientVariant::corrected,
                               mps::GradientVariant::correctedFluid})
    {
        EXPECT_NEAR(upwardAcceleration(variant, mps::CorrectedRepulsion::none), 0.0, 1e-9);
        // Along the slide. Measured 0.220 m/s^2 (2D) and 0.315 (3D); to first order in delta
        // (P_i - Pmin_i) d/(rho n0) S delta / l0 = 0.222 and 0.318, with P_i - Pmin_i = 2 rho g
        // l0 (the column's particle 2 l0 above), n0 = 6.54 and 14.42 and the slide's stiffness
        // S = 0.74 and 1.56 (correctedPressureGradient.hpp).
        const double pushed = upwardAcceleration(variant, mps::CorrectedRepulsion::pMin);
        std::cout << d << "D " << mps::name(variant)
                  << ": upward acceleration of the column slid by "
                  << delta << " l0, with the repulsion " << pushed << " m/s^2\n";
        EXPECT_GT(pushed, 0.1);
    }
}

TEST_P(CorrectedGradient, withoutRepulsionExactForLinearFieldOnAnyDisorder)
{
    // A disorder that is not odd about the centre, so that sum w r / r^2 is not zero: eq. (7)'s
    // repulsion then adds to the fit, and only correctedRepulsion none is exact.
    const int d = GetParam();
    mps::test::Lattice lattice(d, 5, 0.01, 2.1, 2.1, 2.1);
    auto& p = lattice.particles;
    const Vector slope = d == 3 ? Vector(3.0e3, -2.0e3, 9.8e3) : Vector(3.0e3, 9.8e3, 0.0);
    const int up = d - 1;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.position[i][up] > 0) // the rows above the centre pressed towards it
        {
            p.position[i][up] -= 0.1 * lattice.parameters.l0;
        }
    }
    disorder(lattice, 0.0, slope);
    const auto gradient = [&](mps::CorrectedRepulsion repulsion)
    {
        return mps::pressureGradient(lattice.centre, lattice.particles,
                                     lattice.neighbours[lattice.centre], lattice.parameters,
                                     mps::GradientVariant::corrected, false, repulsion);
    };
    const Vector none = gradient(mps::CorrectedRepulsion::none);
    EXPECT_LT((none - slope).norm(), 1e-9 * slope.norm()) << none.transpose();
    const Vector pMin = gradient(mps::CorrectedRepulsion::pMin);
    EXPECT_GT((pMin - slope).norm(), 0.01 * slope.norm()) << pMin.transpose();
}

INSTANTIATE_TEST_SUITE_P(Dimensions, CorrectedGradient, ::testing::Values(2, 3));
} // namespace
