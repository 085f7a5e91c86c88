// SPDX-License-Identifier: GPL-3.0-or-later
//- The sub-particle-scale eddy viscosity (scheme/subParticleScale.hpp): on a lattice the strain
//  rate of a simple shear is its shear rate and that of a rigid rotation is zero, nu_t is
//  (Cs l0)^2 |S|, the viscous term with nu_t = 0 is nu times the MPS Laplacian, and the pairs of
//  fluid particles exchange momentum without changing its sum. The setting: off unless its
//  block is there, Cs read, summarised and checked.
#include "../operators/LatticeFixture.hpp"
#include "readSchemes.hpp"

#include "operators/laplacian.hpp"
#include "scheme/subParticleScale.hpp"

#include <Eigen/Geometry> // cross
#include <gtest/gtest.h>

#include <random>

namespace
{
using mps::Vector;

constexpr double l0 = 0.01;

mps::test::Lattice lattice3d() { return mps::test::Lattice(3, 4, l0, 2.1, 2.1, 2.1); }

TEST(SubParticleScale, strainRateOfASimpleShearIsItsShearRate)
{
    // u = (gamma z, 0, 0): S_xz = S_zx = gamma / 2, so sqrt(2 S:S) = gamma. The MPS gradient is
    // exact for a linear field on a perfect lattice, so this holds to round-off.
    auto lattice = lattice3d();
    const double gamma = 37.0;
    for (std::size_t i = 0; i < lattice.particles.size(); ++i)
    {
        lattice.particles.velocity[i] = Vector(gamma * lattice.particles.position[i].z(), 0, 0);
    }
    const std::size_t c = lattice.centre;
    EXPECT_NEAR(mps::strainRateMagnitude(c, lattice.particles, lattice.neighbours[c],
                                         lattice.parameters),
                gamma, 1e-10 * gamma);
}

TEST(SubParticleScale, aRigidRotationHasNoStrainAndNoEddyViscosity)
{
    auto lattice = lattice3d();
    const Vector omega(3.0, -1.0, 2.0);
    for (std::size_t i = 0; i < lattice.particles.size(); ++i)
    {
        lattice.particles.velocity[i] = omega.cross(lattice.particles.position[i]);
    }
    std::vector<mps::Scalar> nuT;
    const std::vector<char> isFluid(lattice.particles.size(), 1);
    mps::eddyViscosity({true, 0.12}, lattice.particles, lattice.neighbours, isFluid,
                       lattice.parameters, nuT);
    EXPECT_NEAR(nuT[lattice.centre], 0.0, 1e-12 * (0.12 * l0) * (0.12 * l0) * omega.norm());
}

TEST(SubParticleScale, eddyViscosityIsSmagorinskysOverTheSpacing)
{
    auto lattice = lattice3d();
    const double gamma = 20.0, cs = 0.15;
    for (std::size_t i = 0; i < lattice.particles.size(); ++i)
    {
        lattice.particles.velocity[i] = Vector(0, gamma * lattice.particles.position[i].x(), 0);
    }
    std::vector<mps::Scalar> nuT;
    std::vector<char> isFluid(lattice.particles.size(), 1);
    isFluid[0] = 0; // a wall particle gets none
    mps::eddyViscosity({true, cs}, lattice.particles, lattice.neighbours, isFluid,
                       lattice.parameters, nuT);
    EXPECT_NEAR(nuT[lattice.centre], (cs * l0) * (cs * l0) * gamma, 1e-10 * l0 * l0 * gamma);
    EXPECT_EQ(nuT[0], 0.0);
}

TEST(SubParticleScale, withoutEddyViscosityTheTermIsNuTimesTheLaplacian)
{
    auto lattice = lattice3d();
    std::mt19937 random(7);
    std::uniform_real_distribution<double> speed(-1.0, 1.0);
    for (auto& u : lattice.particles.velocity)
    {
        u = Vector(speed(random), speed(random), speed(random));
    }
    const std::vector<char> isFluid(lattice.particles.size(), 1);
    const std::vector<mps::Scalar> nuT(lattice.particles.size(), 0.0);
    const std::size_t c = lattice.centre;
    const Vector expected = lattice.parameters.nu * mps::laplacian(c, lattice.particles.velocity,
                                                                   lattice.neighbours[c],
                                                                   lattice.parameters);
    const Vector term = mps::turbulentViscousAcceleration(c, lattice.particles,
                                                          lattice.neighbours[c], isFluid, nuT,
                                                          lattice.parameters);
    EXPECT_LT((term - expected).norm(), 1e-12 * expected.norm());
}

TEST(SubParticleScale, fluidPairsKeepTheSumOfMomentum)
{
    // A random velocity field on a block of fluid alone: every pair's exchange is symmetric, so
    // the accelerations sum to zero (to round-off of their size), and the eddy viscosity is
    // not zero (the check is not of the molecular part alone).
    auto lattice = mps::test::Lattice(3, 3, l0, 2.1, 2.1, 2.1);
    std::mt19937 random(11);
    std::uniform_real_distribution<double> speed(-1.0, 1.0);
    for (auto& u : lattice.particles.velocity)
    {
        u = Vector(speed(random), speed(random), speed(random));
    }
    const std::size_t n = lattice.particles.size();
    const std::vector<char> isFluid(n, 1);
    std::vector<mps::Scalar> nuT;
    mps::eddyViscosity({true, 0.12}, lattice.particles, lattice.neighbours, isFluid,
                       lattice.parameters, nuT);
    Vector sum = Vector::Zero();
    double size = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        ASSERT_GT(nuT[i], 10 * lattice.parameters.nu); // the eddy part dominates
        const Vector a = mps::turbulentViscousAcceleration(i, lattice.particles,
                                                           lattice.neighbours[i], isFluid, nuT,
                                                           lattice.parameters);
        sum += a;
        size += a.norm();
    }
    EXPECT_LT(sum.norm(), 1e-12 * size);
}

const std::string schemes = "radius: {numberDensity: 2.1, laplacian: 2.1}\n"
                            "gradient: symmetric\n"
                            "surfaceDetection: {type: numberDensity, beta: 0.97}\n";

TEST(SubParticleScaleSetting, offUnlessItsBlockIsThere)
{
    const auto settings = mps::test::readSchemes(schemes);
    EXPECT_FALSE(settings.subParticleScale.enabled);
    EXPECT_NE(settings.summary().find("subParticleScale  off"), std::string::npos);
}

TEST(SubParticleScaleSetting, smagorinskyConstantIsReadAndSummarised)
{
    const auto settings =
        mps::test::readSchemes(schemes + "subParticleScale: {smagorinskyConstant: 0.15}\n");
    EXPECT_TRUE(settings.subParticleScale.enabled);
    EXPECT_DOUBLE_EQ(settings.subParticleScale.smagorinskyConstant, 0.15);
    EXPECT_NE(settings.summary().find("subParticleScale  Smagorinsky, Cs 0.15"),
              std::string::npos)
        << settings.summary();
    EXPECT_DOUBLE_EQ(mps::test::readSchemes(schemes + "subParticleScale: {}\n")
                         .subParticleScale.smagorinskyConstant,
                     0.12);
}

TEST(SubParticleScaleSetting, aConstantOutOfRangeNamesTheFileLineAndRange)
{
    const std::string message = mps::test::schemesReadError(
        schemes + "subParticleScale:\n    smagorinskyConstant: 2\n");
    EXPECT_NE(message.find("system/mpsSchemes:5"), std::string::npos) << message;
    EXPECT_NE(message.find("(0, 0.5]"), std::string::npos) << message;
}
} // namespace
