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
    const mps::Domain domain = mps::domainOf(p, Vector(0, 0, -9.8));
    EXPECT_DOUBLE_EQ(domain.low[2], 0.0);
    EXPECT_GT(domain.high[2], 1e100);
    EXPECT_DOUBLE_EQ(domain.wallHeight, 0.0); // both wall particles lie at z = 0
    EXPECT_EQ(mps::removeParticlesOutside(p, domain), 2u);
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
    EXPECT_EQ(mps::removeParticlesOutside(p, mps::domainOf(p, Vector(0, 0, -9.8))), 2u);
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
    EXPECT_DOUBLE_EQ(mps::domainOf(p, Vector(0, 0, -9.8)).wallHeight, 2.0);
    EXPECT_DOUBLE_EQ(mps::domainOf(p, Vector(-9.8, 0, 0)).wallHeight, 4.0);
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
