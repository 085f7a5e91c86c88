// SPDX-License-Identifier: GPL-3.0-or-later
//- Probes on constructed particle sets with known answers.
#include "StillLayer.hpp"
#include "core/Error.hpp"
#include "sampling/Probe.hpp"

#include <gtest/gtest.h>

namespace mps::test
{
namespace
{
std::unique_ptr<Probe> probe(const std::string& yaml, const ProbeContext& context = {})
{
    const Dictionary dict = Dictionary::fromString(yaml, "sampleDict");
    auto result = makeProbe("set", dict, context);
    dict.checkUnknownKeys();
    return result;
}
} // namespace

TEST(WaterHeight, StillLayerWithinHalfASpacing)
{
    StillLayer layer;
    const auto gauge = probe("type: waterHeight\nup: [0, 0, 1]\n"
                             "gauges: {centre: [0, 0, 0], between: [0.005, 0.005, 0]}");
    EXPECT_EQ(gauge->columns(), (std::vector<std::string>{"centre", "between"}));
    for (const double h : gauge->sample(layer.particles, layer.l0))
    {
        EXPECT_NEAR(h, layer.depth, 0.5 * layer.l0);
    }
}

TEST(WaterHeight, SprayAboveAGapIsNotWater)
{
    StillLayer layer;
    for (int k = 0; k < 3; ++k) // a droplet cluster 4 l0 above the surface
    {
        layer.particles.add(Vector(0, 0, layer.depth + (4 + k) * layer.l0), ParticleType::fluid);
    }
    layer.particles.add(Vector(0.5, 0.5, 0.05), ParticleType::fluid); // a drop over dry floor
    const auto gauge = probe("type: waterHeight\nup: [0, 0, 1]\n"
                             "gauges: {wet: [0, 0, 0], dry: [0.5, 0.5, 0]}");
    const auto h = gauge->sample(layer.particles, layer.l0);
    EXPECT_NEAR(h[0], layer.depth, 0.5 * layer.l0);
    EXPECT_EQ(h[1], 0.0);
}

TEST(PointPressure, HydrostaticWithinThreePercentAtTheFloorAndMidDepth)
{
    StillLayer layer;
    const auto sensors = probe("type: pressure\npoints: {floor: [0, 0, 0], "
                               "mid: [0.003, 0.002, 0.05], off: [0, 0, 0.004]}");
    const auto p = sensors->sample(layer.particles, layer.l0);
    const double rhoG = layer.rho * layer.g;
    EXPECT_NEAR(p[0], rhoG * layer.depth, 0.03 * rhoG * layer.depth);
    EXPECT_NEAR(p[1], rhoG * 0.05, 0.03 * rhoG * 0.05);
    EXPECT_NEAR(p[2], rhoG * (layer.depth - 0.004), 0.03 * rhoG * layer.depth);
}

TEST(PointPressure, ShepardReadsLowAtAWallFaceAsDocumented)
{
    StillLayer layer;
    const double exact = layer.rho * layer.g * layer.depth;
    const auto shepard =
        probe("type: pressure\ninterpolation: shepard\npoints: {floor: [0, 0, 0]}");
    const auto linear = probe("type: pressure\npoints: {floor: [0, 0, 0]}");
    const double pShepard = shepard->sample(layer.particles, layer.l0)[0];
    const double pLinear = linear->sample(layer.particles, layer.l0)[0];
    EXPECT_LT(pShepard, exact - 0.2 * layer.rho * layer.g * layer.l0); // centroid in the fluid
    EXPECT_NEAR(pLinear, exact, 1e-9 * exact);                         // exact: linear field
}

TEST(PointPressure, DryPointReadsZero)
{
    StillLayer layer;
    EXPECT_EQ(probe("type: pressure\npoints: {air: [0, 0, 1]}")->sample(layer.particles,
                                                                        layer.l0)[0],
              0.0);
}

TEST(WallForce, FloorCarriesTheWeightOfTheWaterAbove)
{
    StillLayer layer;
    const auto force = probe("type: force\ngroups: {floor: {min: [-0.03, -0.03, -0.001], "
                             "max: [0.03, 0.03, 0.001]}}");
    EXPECT_EQ(force->columns(), (std::vector<std::string>{"floor_Fx", "floor_Fy", "floor_Fz"}));
    const auto f = force->sample(layer.particles, layer.l0);
    const double expected = -49 * layer.rho * layer.g * layer.depth * layer.l0 * layer.l0;
    EXPECT_NEAR(f[0], 0.0, 1e-9);
    EXPECT_NEAR(f[1], 0.0, 1e-9);
    EXPECT_NEAR(f[2], expected, 1e-9 * std::abs(expected));
}

TEST(Energy, KineticAndPotentialOfKnownParticles)
{
    Particles particles;
    particles.dimension = 2;
    particles.add(Vector(0, 1, 0), ParticleType::fluid);
    particles.add(Vector(0, 3, 0), ParticleType::fluid);
    particles.add(Vector(0, 9, 0), ParticleType::wall); // not fluid: no energy
    particles.velocity[0] = Vector(3, 4, 0);
    const ProbeContext context{1000, Vector(0, -10, 0), {}};
    const auto energy = probe("type: energy", context);
    const auto e = energy->sample(particles, 0.1);
    const double m = 1000 * 0.1 * 0.1;
    EXPECT_DOUBLE_EQ(e[0], 0.5 * m * 25);
    EXPECT_DOUBLE_EQ(e[1], m * 10 * (1 + 3));
    EXPECT_DOUBLE_EQ(e[2], e[0] + e[1]);
}

TEST(SurgeFront, KnownFrontIgnoresADropletAhead)
{
    StillLayer layer; // fluid x in [-6, 6] l0
    layer.particles.add(Vector(0.2, 0, 0.01), ParticleType::fluid);
    const auto front = probe("type: surgeFront\norigin: [-0.06, 0, 0]\ndirection: [1, 0, 0]");
    EXPECT_NEAR(front->sample(layer.particles, layer.l0)[0], 0.12, 1e-12);
}

TEST(ColumnHeight, StillLayerAtTheWall)
{
    StillLayer layer;
    const auto height = probe("type: columnHeight\norigin: [-0.06, 0, 0]\nup: [0, 0, 1]\n"
                              "across: [1, 0, 0]\nwidth: 0.015");
    EXPECT_NEAR(height->sample(layer.particles, layer.l0)[0], layer.depth, 1e-12);
}

TEST(Probe, UnknownTypeListsTheValidOnes)
{
    try
    {
        probe("type: presure");
        FAIL() << "no error";
    }
    catch (const Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("waterHeight"), std::string::npos) << e.what();
    }
}
} // namespace mps::test
