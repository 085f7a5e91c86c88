// SPDX-License-Identifier: GPL-3.0-or-later
//- The domain is the walls' box, open against gravity; fluid outside it is removed and
//  counted; the physics check names non-finite and too-fast particles.
#include "simulation/Domain.hpp"
#include "simulation/physicsFault.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using mps::ParticleType;
using mps::Vector;

mps::Particles tankWithWater()
{
    mps::Particles p;
    p.add(Vector(0, 0, 0), ParticleType::wall);
    p.add(Vector(1, 1, 0), ParticleType::dummy);
    p.add(Vector(0.5, 0.5, 0.5), ParticleType::fluid); // inside
    p.add(Vector(0.5, 0.5, 9.0), ParticleType::fluid); // above the open top: kept
    p.add(Vector(1.5, 0.5, 0.5), ParticleType::fluid); // beyond a wall: removed
    p.add(Vector(0.5, 0.5, -1.0), ParticleType::fluid); // below the floor: removed
    return p;
}

TEST(Domain, openAgainstGravityAndRemovesFluidOutside)
{
    mps::Particles p = tankWithWater();
    const mps::Domain domain = mps::domainOf(p, Vector(0, 0, -9.8), 0.1);
    EXPECT_DOUBLE_EQ(domain.low[2], 0.0);
    EXPECT_GT(domain.high[2], 1e100);
    EXPECT_DOUBLE_EQ(domain.wallHeight, 0.0); // both wall particles lie at z = 0
    EXPECT_EQ(mps::removeParticlesOutside(p, domain).removed, 2u);
    ASSERT_EQ(p.size(), 4u);
    EXPECT_EQ(p.id, (std::vector<mps::Label>{0, 1, 2, 3})); // order and ids kept
    EXPECT_EQ(p.countByType()[0], 2u);
}

TEST(Domain, removalKeepsTheOptionalArraysWithTheirParticle)
{
    // A clipped run's solution before the clip and the eddy viscosity go with their particle,
    // as every array does.
    mps::Particles p = tankWithWater();
    p.unclippedPressure.resize(p.size());
    p.eddyViscosity.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.unclippedPressure[i] = -100.0 * static_cast<double>(p.id[i]);
        p.eddyViscosity[i] = 1e-6 * static_cast<double>(p.id[i]);
    }
    EXPECT_EQ(mps::removeParticlesOutside(p, mps::domainOf(p, Vector(0, 0, -9.8), 0.1)).removed,
              2u);
    ASSERT_EQ(p.unclippedPressure.size(), p.size());
    ASSERT_EQ(p.eddyViscosity.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.unclippedPressure[i], -100.0 * static_cast<double>(p.id[i]));
        EXPECT_EQ(p.eddyViscosity[i], 1e-6 * static_cast<double>(p.id[i]));
    }
}

TEST(Domain, wallHeightAlongGravity)
{
    mps::Particles p;
    p.add(Vector(0, 0, 0), ParticleType::wall);
    p.add(Vector(4, 1, 2), ParticleType::wall);
    EXPECT_DOUBLE_EQ(mps::domainOf(p, Vector(0, 0, -9.8), 0.1).wallHeight, 2.0);
    EXPECT_DOUBLE_EQ(mps::domainOf(p, Vector(-9.8, 0, 0), 0.1).wallHeight, 4.0);
}

//- A 2D tank's side wall to y = 5 l0 (wall layer x = 0, dummies x = -1, -2) on a floor (wall
//  layer y = 0, dummies y = -1, -2), the water at x > 0.
mps::Particles openTank(double l0)
{
    mps::Particles p;
    p.dimension = 2;
    for (int j = -2; j <= 5; ++j)
    {
        for (int i = -2; i <= 6; ++i)
        {
            const bool wall = (i == 0 && j >= 0) || (j == 0 && i >= 0);
            if (i <= 0 || j <= 0)
            {
                p.add(l0 * Vector(i, j, 0), wall ? ParticleType::wall : ParticleType::dummy);
            }
        }
    }
    return p;
}

TEST(Domain, tellsFluidOverTheTopFromFluidThroughAWall)
{
    const double l0 = 0.01;
    mps::Particles p = openTank(l0);
    p.add(l0 * Vector(-2.3, 6.2, 0), ParticleType::fluid);  // came over the rim, falls outside
    p.add(l0 * Vector(-2.3, 5.1, 0), ParticleType::fluid);  // just over the top row: over it
    p.add(l0 * Vector(-2.3, 2.0, 0), ParticleType::fluid);  // through the wall, low down
    p.add(l0 * Vector(-2.3, 4.9, 0), ParticleType::fluid);  // through the top row's dummies
    p.add(l0 * Vector(3.0, -2.4, 0), ParticleType::fluid);  // through the floor
    p.add(l0 * Vector(3.0, 9.0, 0), ParticleType::fluid);   // above the open top: kept
    mps::RemovedFluid removed =
        mps::removeParticlesOutside(p, mps::domainOf(p, Vector(0, -9.8, 0), l0));
    EXPECT_EQ(removed.removed, 5u);
    EXPECT_EQ(removed.overTop, 2u);
    EXPECT_EQ(p.countByType()[0], 1u);
    // Without gravity there is no top: whatever leaves went through a wall.
    p = openTank(l0);
    p.add(l0 * Vector(-2.3, 6.2, 0), ParticleType::fluid);
    removed = mps::removeParticlesOutside(p, mps::domainOf(p, Vector::Zero(), l0));
    EXPECT_EQ(removed.removed, 1u);
    EXPECT_EQ(removed.overTop, 0u);
}

TEST(PhysicsFault, namesNonFiniteAndTooFastParticles)
{
    mps::Particles p = tankWithWater();
    const double n0 = 8.0;
    EXPECT_FALSE(mps::physicsFault(p, n0, 10.0));
    p.velocity[2] = Vector(0, 0, 20.0);
    p.velocity[3] = Vector(NAN, 0, 0);
    p.numberDensity[2] = 12.0;
    const auto fault = mps::physicsFault(p, n0, 10.0);
    ASSERT_TRUE(fault);
    EXPECT_NE(fault->find("2 fluid particles"), std::string::npos) << *fault;
    EXPECT_NE(fault->find("id 3 "), std::string::npos) << *fault; // the NaN one, listed first
    EXPECT_NE(fault->find("id 2 "), std::string::npos) << *fault;
    // The number density as the ratio MPS reads as rho*/rho0, not n itself.
    EXPECT_NE(fault->find("number density n*/n0 = 1.5\n"), std::string::npos) << *fault;
    EXPECT_NE(fault->find("Advice"), std::string::npos);
}
} // namespace
