// SPDX-License-Identifier: GPL-3.0-or-later
//- The probes of the stability study on constructed particle sets: numberDensityError is 0 on
//  the lattice, leaves out the particles near the free surface, and reads a uniform
//  compression; wallPenetration counts a fluid particle past the middle of the first two wall
//  layers and no other.
#include "kernel/ReferenceValues.hpp"
#include "kernel/weight.hpp"
#include "sampling/Probe.hpp"

#include <gtest/gtest.h>

namespace mps::test
{
namespace
{
constexpr double l0 = 0.01;

//- The probes of a 2D case: g along -y.
std::unique_ptr<Probe> probe(const std::string& yaml)
{
    const Dictionary dict = Dictionary::fromString(yaml, "sampleDict");
    ProbeContext context;
    context.g = Vector(0, -9.8, 0);
    auto result = makeProbe("set", dict, context);
    dict.checkUnknownKeys();
    return result;
}

//- A 2D block of 20 x 20 fluid particles with free faces all round.
Particles block(double scale = 1.0)
{
    Particles p;
    p.dimension = 2;
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 20; ++i)
            p.add(scale * l0 * Vector(i, j, 0), ParticleType::fluid);
    return p;
}
} // namespace

TEST(NumberDensityError, zeroOnTheLatticeAwayFromTheSurface)
{
    const auto values = probe("type: numberDensityError")->sample(block(), l0);
    EXPECT_LT(values[0], 1e-12);
    EXPECT_LT(values[1], 1e-12);
    // Interior particles exist, and none within 2 l0 of a free face (those have n < n0).
    EXPECT_GT(values[2], 100);
    EXPECT_LE(values[2], 16 * 16);
}

TEST(NumberDensityError, readsAUniformCompression)
{
    const Particles squeezed = block(0.98);
    const auto values = probe("type: numberDensityError")->sample(squeezed, l0);
    // Every interior particle sees the lattice shrunk by 2 %: n of the centre particle.
    double n = 0;
    const Vector centre = squeezed.position[10 * 20 + 10];
    for (const Vector& x : squeezed.position)
    {
        const double r = (x - centre).norm();
        n += r > 0 ? weight(r, 2.1 * l0) : 0.0;
    }
    const double n0 = latticeNumberDensity(2, l0, 2.1 * l0);
    EXPECT_GT(n / n0 - 1, 0.01);
    EXPECT_NEAR(values[0], n / n0 - 1, 1e-9);
    EXPECT_NEAR(values[1], n / n0 - 1, 1e-9);
}

TEST(WallPenetration, countsOnlyFluidPastTheFirstWallLayer)
{
    Particles p;
    p.dimension = 2;
    for (int i = -5; i <= 5; ++i)
    {
        p.add(l0 * Vector(i, 0, 0), ParticleType::wall);
        p.add(l0 * Vector(i, -1, 0), ParticleType::dummy);
        p.add(l0 * Vector(i, -2, 0), ParticleType::dummy);
        p.add(l0 * Vector(i, 1, 0), ParticleType::fluid);
    }
    const auto wall = probe("type: wallPenetration");
    EXPECT_EQ(wall->sample(p, l0)[0], 0.0);
    p.add(l0 * Vector(0.2, -0.3, 0), ParticleType::fluid); // in the wall layer, nearer to it
    EXPECT_EQ(wall->sample(p, l0)[0], 0.0);
    p.add(l0 * Vector(2.1, -0.7, 0), ParticleType::fluid); // past the middle: nearer a dummy
    p.add(l0 * Vector(-3, -1.5, 0), ParticleType::fluid);  // between the dummy layers
    EXPECT_EQ(wall->sample(p, l0)[0], 2.0);
    EXPECT_EQ(wall->sample(p, l0)[1], 0.0); // under the floor's wall layer: in it, not on top
}

TEST(WallPenetration, fluidOnAnOpenWallsTopIsOnItNotInIt)
{
    // A vertical wall to y = 5 l0 with an open end: wall layer x = 0, dummies x = -1, -2.
    Particles p;
    p.dimension = 2;
    for (int j = 0; j <= 5; ++j)
    {
        p.add(l0 * Vector(0, j, 0), ParticleType::wall);
        p.add(l0 * Vector(-1, j, 0), ParticleType::dummy);
        p.add(l0 * Vector(-2, j, 0), ParticleType::dummy);
    }
    const auto wall = probe("type: wallPenetration");
    p.add(l0 * Vector(-1.5, 5.3, 0), ParticleType::fluid); // resting in a hollow of the end face
    std::vector<double> values = wall->sample(p, l0);
    EXPECT_EQ(values[0], 0.0);
    EXPECT_EQ(values[1], 1.0);
    p.add(l0 * Vector(-0.6, 4.6, 0), ParticleType::fluid); // sunk between the top rows: in it
    values = wall->sample(p, l0);
    EXPECT_EQ(values[0], 1.0);
    EXPECT_EQ(values[1], 1.0);
}
} // namespace mps::test
