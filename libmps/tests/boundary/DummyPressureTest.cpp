// SPDX-License-Identifier: GPL-3.0-or-later
//- Dummies carrying the wall's pressure (dummyPressure.hpp): each dummy takes the pressure of
//  its nearest wall particle, found once and kept by id through the solver's reordering, or 0
//  with no wall within reach; and with them in the pair sum of
//  eq. (8) a fluid particle one layer above a floor in uniform pressure has the complete
//  neighbourhood of the bulk, so it feels no force, where without them it is pulled towards the
//  floor by exactly the missing dummy term.
#include "boundary/dummyPressure.hpp"
#include "kernel/ReferenceValues.hpp"
#include "kernel/weight.hpp"
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "operators/pressureGradient.hpp"

#include <gtest/gtest.h>

namespace
{
using mps::ParticleType;
using mps::Vector;

constexpr double l0 = 0.01;
constexpr double re = 2.1 * l0;

//- A floor on the lattice: dummies at z = -2, -1 l0, the wall row at z = 0, fluid from z = 1 to
//  4 l0, -3..3 l0 across; and at x = 20 l0 a wall particle with a dummy 3 l0 under it, out of
//  reach.
struct Floor
{
    mps::Particles particles;
    mps::CellList cells;
    std::size_t probe = 0; // the fluid particle at (0, 0, 1 l0)
    std::size_t farDummy = 0;

    Floor()
    {
        for (int k = -2; k <= 4; ++k)
        {
            for (int j = -3; j <= 3; ++j)
            {
                for (int i = -3; i <= 3; ++i)
                {
                    const ParticleType type = k < 0    ? ParticleType::dummy
                                              : k == 0 ? ParticleType::wall
                                                       : ParticleType::fluid;
                    if (i == 0 && j == 0 && k == 1)
                    {
                        probe = particles.size();
                    }
                    particles.add(l0 * Vector(i, j, k), type);
                }
            }
        }
        particles.add(l0 * Vector(20, 0, 0), ParticleType::wall);
        farDummy = particles.size();
        particles.add(l0 * Vector(20, 0, -3), ParticleType::dummy);
        cells.build(particles.position, re, 3);
    }
};

//- A different pressure on every wall particle, so a test sees which one a dummy took.
double wallPressure(const Vector& x, double offset) { return offset + 10 * x.x() / l0 + x.y() / l0; }

//- Every dummy but the far one carries the pressure of the wall particle straight above it, 1
//  or 2 l0 away; the far one 0. Returns the number of dummies checked.
int expectWallAbove(const mps::Particles& p, std::size_t farDummy, double offset)
{
    int checked = 0;
    for (std::size_t d = 0; d < p.size(); ++d)
    {
        if (p.type[d] != ParticleType::dummy)
        {
            continue;
        }
        const Vector above(p.position[d].x(), p.position[d].y(), 0);
        const double expected = p.id[d] == static_cast<mps::Label>(farDummy) ? 0.0 : wallPressure(above, offset);
        EXPECT_DOUBLE_EQ(p.pressure[d], expected) << "dummy at " << (p.position[d] / l0).transpose();
        ++checked;
    }
    return checked;
}

TEST(DummyPressure, eachDummyTakesItsNearestWallParticlesPressureThroughReordering)
{
    Floor floor;
    mps::Particles& p = floor.particles;
    const auto setPressures = [&](double offset)
    {
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            p.pressure[i] = p.type[i] == ParticleType::wall ? wallPressure(p.position[i], offset)
                                                            : 123.0;
        }
    };
    mps::NearestWallPressure dummies;
    setPressures(1000);
    dummies.assign(p, floor.cells, re);
    EXPECT_EQ(expectWallAbove(p, floor.farDummy, 1000), 2 * 49 + 1);

    // The solver reorders the particles every step; the walls found first are kept by id
    // (the cell list passed now is stale, and a second search with it would go wrong).
    std::vector<std::size_t> reversed(p.size());
    for (std::size_t k = 0; k < p.size(); ++k)
    {
        reversed[k] = p.size() - 1 - k;
    }
    p.permute(reversed);
    setPressures(2000);
    dummies.assign(p, floor.cells, re);
    EXPECT_EQ(expectWallAbove(p, floor.farDummy, 2000), 2 * 49 + 1);
}

TEST(DummyPressure, completesTheNeighbourhoodOfEquationEightAtTheWall)
{
    Floor floor;
    mps::Particles& p = floor.particles;
    constexpr double pressure = 1000;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.pressure[i] = p.type[i] == ParticleType::dummy ? 0.0 : pressure;
    }
    mps::NearestWallPressure().assign(p, floor.cells, re);

    mps::MpsParameters parameters;
    parameters.dimension = 3;
    parameters.l0 = l0;
    parameters.reNumberDensity = parameters.reGradient = parameters.reLaplacian = re;
    parameters.reference = mps::referenceValues(3, l0, re, re, re);
    mps::NeighbourList neighbours;
    neighbours.build(p.position, floor.cells, re, std::vector<char>(p.size(), 1));
    const auto gradient = [&](bool dummiesCarryPressure)
    {
        return mps::pressureGradient(floor.probe, p, neighbours[floor.probe], parameters,
                                     mps::GradientVariant::symmetric, dummiesCarryPressure);
    };
    // With the dummies the probe's neighbourhood within 2.1 l0 is the bulk's: no force.
    const double scale = 3 / parameters.reference.n0Gradient * 2 * pressure / l0;
    EXPECT_LT(gradient(true).norm(), 1e-12 * scale);
    // Without them it misses the dummy 2 l0 straight below, (P + P) w(2 l0) / (2 l0)^2 times
    // (0, 0, -2 l0): the gradient points up by that much, the correction pulls the particle down.
    const Vector expected(0, 0,
                          3 / parameters.reference.n0Gradient * 2 * pressure *
                              mps::weight(2 * l0, re) / (4 * l0 * l0) * 2 * l0);
    EXPECT_LT((gradient(false) - expected).norm(), 1e-9 * expected.norm())
        << gradient(false).transpose() << " against " << expected.transpose();
}
} // namespace
