// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/ParticleFile.hpp"

#include "core/Error.hpp"
#include "TempFolder.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>

namespace mps::test
{
namespace
{
//- Two fluid, one wall and one dummy particle with awkward values: 1/3, -0, denormals, 1e300
//  and an id above 2^53, which a trip through double would round.
Particles mixedSet(int dimension)
{
    Particles p;
    p.dimension = dimension;
    const double z = dimension == 3 ? 0.7 : 0.0;
    p.add(Vector(0.1, 0.2, z), ParticleType::fluid);
    p.add(Vector(1.0 / 3.0, -0.0, z), ParticleType::fluid);
    p.add(Vector(1e300, 5e-324, z), ParticleType::wall);
    p.add(Vector(-2.5, 1e-17, z), ParticleType::dummy);
    p.velocity = {Vector(1, 2, 3), Vector(-1.0 / 7.0, 0, 0), Vector::Zero(), Vector(0, 0, -0.0)};
    p.pressure = {101325.0 / 3.0, 0.0, -1e-300, 2.2250738585072014e-308};
    p.numberDensity = {6.539, 7.0 / 9.0, 0.0, 1.0};
    p.id = {7, (Label(1) << 60) + 1, 0, 3};
    return p;
}

void expectBitwiseEqual(double expected, double actual, const char* what)
{
    EXPECT_EQ(std::bit_cast<std::uint64_t>(expected), std::bit_cast<std::uint64_t>(actual))
        << what << ": expected " << expected << ", read " << actual;
}

void expectBitwiseEqual(const Particles& expected, const Particles& actual)
{
    ASSERT_EQ(actual.size(), expected.size());
    EXPECT_EQ(actual.dimension, expected.dimension);
    for (std::size_t i = 0; i < expected.size(); ++i)
    {
        for (int c = 0; c < 3; ++c)
        {
            expectBitwiseEqual(expected.position[i][c], actual.position[i][c], "position");
            expectBitwiseEqual(expected.velocity[i][c], actual.velocity[i][c], "velocity");
        }
        expectBitwiseEqual(expected.pressure[i], actual.pressure[i], "pressure");
        expectBitwiseEqual(expected.numberDensity[i], actual.numberDensity[i], "numberDensity");
        EXPECT_EQ(actual.type[i], expected.type[i]);
        EXPECT_EQ(actual.id[i], expected.id[i]);
    }
    ASSERT_EQ(actual.unclippedPressure.size(), expected.unclippedPressure.size());
    for (std::size_t i = 0; i < expected.unclippedPressure.size(); ++i)
    {
        expectBitwiseEqual(expected.unclippedPressure[i], actual.unclippedPressure[i],
                           "unclippedPressure");
    }
    ASSERT_EQ(actual.eddyViscosity.size(), expected.eddyViscosity.size());
    for (std::size_t i = 0; i < expected.eddyViscosity.size(); ++i)
    {
        expectBitwiseEqual(expected.eddyViscosity[i], actual.eddyViscosity[i], "eddyViscosity");
    }
}
} // namespace

TEST(ParticleFile, roundTripIsBitwiseIn2D)
{
    const TempFolder folder;
    const auto file = folder / "0.15/particles.vtu";
    const Particles particles = mixedSet(2);
    const double time = 0.05 * 3; // 0.15000000000000002
    writeParticles(file, particles, time);
    const ParticleState read = readParticles(file);
    expectBitwiseEqual(time, read.time, "time");
    expectBitwiseEqual(particles, read.particles);
    EXPECT_EQ(entries(file.parent_path()), std::vector<std::string>{"particles.vtu"});
}

TEST(ParticleFile, roundTripIsBitwiseIn3D)
{
    const TempFolder folder;
    const auto file = folder / "particles.vtu";
    writeParticles(file, mixedSet(3), 2.8);
    const ParticleState read = readParticles(file);
    EXPECT_EQ(read.time, 2.8);
    expectBitwiseEqual(mixedSet(3), read.particles);
}

TEST(ParticleFile, unclippedPressureRoundTripsWhereThereIsOne)
{
    // A clipped run's file keeps the solution before the clip (a restart's first guess); an
    // unclipped run's file has no such array, and reads back without one.
    const TempFolder folder;
    Particles clipped = mixedSet(3);
    clipped.unclippedPressure = {-1.0 / 3.0, -0.0, 5e-324, -1e300};
    writeParticles(folder / "clipped.vtu", clipped, 0.1);
    expectBitwiseEqual(clipped, readParticles(folder / "clipped.vtu").particles);
    EXPECT_NE(readText(folder / "clipped.vtu").find("Name=\"unclippedPressure\""),
              std::string::npos);

    writeParticles(folder / "plain.vtu", mixedSet(3), 0.1);
    EXPECT_TRUE(readParticles(folder / "plain.vtu").particles.unclippedPressure.empty());
    EXPECT_EQ(readText(folder / "plain.vtu").find("unclippedPressure"), std::string::npos);

    clipped.unclippedPressure.pop_back();
    EXPECT_THROW(writeParticles(folder / "short.vtu", clipped, 0), Error);
}

TEST(ParticleFile, eddyViscosityRoundTripsWhereThereIsOne)
{
    // A run with the sub-particle-scale model writes its nu_t (for ParaView); one without it
    // writes no such array.
    const TempFolder folder;
    Particles turbulent = mixedSet(3);
    turbulent.eddyViscosity = {1.0 / 3.0 * 1e-6, 0.0, 0.0, 0.0};
    writeParticles(folder / "sps.vtu", turbulent, 0.1);
    expectBitwiseEqual(turbulent, readParticles(folder / "sps.vtu").particles);
    EXPECT_NE(readText(folder / "sps.vtu").find("Name=\"eddyViscosity\""), std::string::npos);

    writeParticles(folder / "plain.vtu", mixedSet(3), 0.1);
    EXPECT_TRUE(readParticles(folder / "plain.vtu").particles.eddyViscosity.empty());
    EXPECT_EQ(readText(folder / "plain.vtu").find("eddyViscosity"), std::string::npos);

    turbulent.eddyViscosity.push_back(0.0);
    EXPECT_THROW(writeParticles(folder / "long.vtu", turbulent, 0), Error);
}

TEST(ParticleFile, emptySetRoundTrips)
{
    const TempFolder folder;
    const auto file = folder / "particles.vtu";
    Particles none;
    none.dimension = 2;
    writeParticles(file, none, 0);
    const ParticleState read = readParticles(file);
    EXPECT_TRUE(read.particles.empty());
    EXPECT_EQ(read.particles.dimension, 2);
}

TEST(ParticleFile, rewriteReplacesTheFile)
{
    const TempFolder folder;
    const auto file = folder / "particles.vtu";
    writeParticles(file, mixedSet(2), 0.1);
    Particles fewer = mixedSet(2);
    fewer.resize(2);
    writeParticles(file, fewer, 0.2);
    const ParticleState read = readParticles(file);
    EXPECT_EQ(read.time, 0.2);
    expectBitwiseEqual(fewer, read.particles);
    EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"particles.vtu"});
}

TEST(ParticleFile, fileLooksLikeParaViewExpects)
{
    const TempFolder folder;
    const auto file = folder / "particles.vtu";
    writeParticles(file, mixedSet(2), 0.1);
    const std::string text = readText(file);
    EXPECT_NE(text.find("type=\"UnstructuredGrid\""), std::string::npos);
    EXPECT_NE(text.find("NumberOfCells=\"4\""), std::string::npos) << "one vertex per particle";
    for (const char* name : {"velocity", "pressure", "numberDensity", "type", "id", "TimeValue",
                             "dimension"})
    {
        EXPECT_NE(text.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
    }
    EXPECT_NE(text.find("type=\"Float64\" Name=\"Points\""), std::string::npos) << "Float64 points";
}

TEST(ParticleFile, inconsistentArraysAreNotWritten)
{
    const TempFolder folder;
    Particles broken = mixedSet(2);
    broken.pressure.pop_back();
    EXPECT_THROW(writeParticles(folder / "particles.vtu", broken, 0), Error);
    EXPECT_TRUE(entries(folder.path()).empty());
}
} // namespace mps::test
