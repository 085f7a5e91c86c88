// SPDX-License-Identifier: GPL-3.0-or-later
//- Probe points must lie in the walls' bounding box: a point outside is an input error at its
//  key; points inside or on a face are accepted.
#include "core/Error.hpp"
#include "sampling/Probe.hpp"

#include <gtest/gtest.h>

namespace mps::test
{
namespace
{
//- A 2 x 1 x 1 m tank of wall particles at its corners (the box is all that matters).
ProbeContext tank()
{
    Particles walls;
    walls.dimension = 3;
    walls.add(Vector(0, 0, 0), ParticleType::dummy);
    walls.add(Vector(2, 1, 1), ParticleType::wall);
    walls.add(Vector(1, 0.5, 0.5), ParticleType::fluid); // fluid does not widen the box
    ProbeContext context;
    context.domain = probeDomainOf(walls);
    return context;
}

std::string errorOf(const std::string& yaml)
{
    try
    {
        const Dictionary dict = Dictionary::fromString(yaml, "sampleDict");
        makeProbe("set", dict, tank());
    }
    catch (const InputError& e)
    {
        return e.what();
    }
    return {};
}
} // namespace

TEST(ProbeDomain, boxOfWallAndDummyParticles)
{
    const ProbeDomain domain = tank().domain;
    EXPECT_EQ(domain.low, Vector(0, 0, 0));
    EXPECT_EQ(domain.high, Vector(2, 1, 1));
    EXPECT_TRUE(domain.contains(Vector(2, 1, 1))); // on a corner
    EXPECT_FALSE(domain.contains(Vector(2.001, 0.5, 0.5)));
    EXPECT_TRUE(ProbeDomain{}.contains(Vector(1e20, -1e20, 0))); // no walls: unbounded
}

TEST(ProbeDomain, pointsInsideOrOnTheWallsAreAccepted)
{
    EXPECT_EQ(errorOf("type: pressure\npoints: {P1: [1, 0.5, 0.5], P2: [2, 0, 1]}"), "");
    EXPECT_EQ(errorOf("type: waterHeight\nup: [0, 0, 1]\ngauges: {H1: [0.5, 0.5, 0]}"), "");
    EXPECT_EQ(errorOf("type: surgeFront\norigin: [0, 0, 0]\ndirection: [1, 0, 0]"), "");
}

TEST(ProbeDomain, aPointOutsideIsAnErrorAtItsKey)
{
    // Line 2, column 27: the value of P2 (P1 is inside).
    const std::string error =
        errorOf("type: pressure\npoints: {P1: [1, 0.5, 0.5], P2: [1, 0.5, 1.5]}");
    EXPECT_NE(error.find("sampleDict:2:"), std::string::npos) << error;
    EXPECT_NE(error.find("'points.P2'"), std::string::npos) << error;
    EXPECT_NE(error.find("(1 0.5 1.5) is outside the domain"), std::string::npos) << error;
    EXPECT_NE(error.find("x [0, 2], y [0, 1], z [0, 1] m"), std::string::npos) << error;
}

TEST(ProbeDomain, everyKindOfProbePointIsChecked)
{
    EXPECT_NE(errorOf("type: waterHeight\nup: [0, 0, 1]\ngauges: {H1: [3, 0.5, 0]}")
                  .find("'gauges.H1'"),
              std::string::npos);
    EXPECT_NE(errorOf("type: surgeFront\norigin: [0, -1, 0]\ndirection: [1, 0, 0]")
                  .find("'origin'"),
              std::string::npos);
    EXPECT_NE(errorOf("type: columnHeight\norigin: [0, 0, 5]\nup: [0, 0, 1]\n"
                      "across: [1, 0, 0]\nwidth: 0.1")
                  .find("'origin'"),
              std::string::npos);
    EXPECT_NE(errorOf("type: force\ngroups: {plate: {min: [3, 0, 0], max: [4, 1, 1]}}")
                  .find("'groups.plate.min': the box lies outside the domain"),
              std::string::npos);
}
} // namespace mps::test
