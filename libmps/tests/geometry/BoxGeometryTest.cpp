// SPDX-License-Identifier: GPL-3.0-or-later
// Hand-countable box cases: a 2D tank, an obstacle on a tank floor, overlapping walls.
#include "GeometryTestCase.hpp"

#include "geometry/BoxGeometry.hpp"

namespace mps::test
{
namespace
{
//- Tank 4 x 3 spacings, open top, two layers; fluid box 2 x 2 in its corner.
const char* const tank2D = R"(dimension: 2
spacing: 1
walls:
  - name: tank
    type: box
    min: [0, 0]
    max: [4, 3]
    solid: outside
    layers: 2
    open: [yMax]
fluid:
  - name: pool
    type: box
    min: [0, 0]
    max: [2, 2]
)";

//- Tank 10 x 4 x 6 spacings, open top; a block 2 x 2 x 2 on its floor; fluid to z = 3.
const char* const obstacle3D = R"(dimension: 3
spacing: 0.5
origin: [1, 2, 3]
walls:
  - name: tank
    type: box
    min: [1, 2, 3]
    max: [6, 4, 6]
    solid: outside
    open: [zMax]
  - name: block
    type: box
    min: [3, 2.5, 3]
    max: [4, 3.5, 4]
    solid: inside
fluid:
  - name: layer
    type: box
    min: [1, 2, 3]
    max: [6, 4, 4.5]
)";
} // namespace

TEST(BoxGeometry, tank2DByHand)
{
    const auto [particles, report] = generate(tank2D);
    EXPECT_EQ(particles.dimension, 2);
    // Grown box i -1..5, j -1..3 (35 points) less the inside i 1..3, j 1..3 (9).
    EXPECT_EQ(report.regions[0].total(), 26u);
    // Layer 0: i = 0 and i = 4 for j 0..3, and j = 0 for i 1..3.
    EXPECT_EQ(report.regions[0][ParticleType::wall], 11u);
    EXPECT_EQ(report.regions[0][ParticleType::dummy], 15u);
    // Fluid i 1..2, j 1..2: the column's points on x = 0 and y = 0 are wall.
    EXPECT_EQ(report.regions[1][ParticleType::fluid], 4u);
    EXPECT_EQ(particles.size(), 30u);
    for (const auto& x : particles.position)
    {
        EXPECT_EQ(x.z(), 0.0);
    }
    EXPECT_EQ(particles.position.front(), Vector(-1, -1, 0)); // lattice order: i fastest
    EXPECT_EQ(particles.position.back(), Vector(2, 2, 0));
}

TEST(BoxGeometry, tankLayersAreLatticeDistances)
{
    const Lattice lattice(2, 1.0, Vector::Zero());
    const auto dict = Dictionary::fromString(tank2D, dictName).subDictList("walls")[0];
    const BoxWall tank(dict, lattice);
    EXPECT_EQ(tank.layerOf({2, 1, 0}), WallGeometry::fluidSide);
    EXPECT_EQ(tank.layerOf({2, 3, 0}), WallGeometry::fluidSide); // on the open face's plane
    EXPECT_EQ(tank.layerOf({0, 2, 0}), 0);
    EXPECT_EQ(tank.layerOf({-1, -1, 0}), 1);
    EXPECT_EQ(tank.layerOf({-3, 1, 0}), 3);
    EXPECT_EQ(tank.layerOf({0, 4, 0}), WallGeometry::beyond);    // past the open top
    EXPECT_EQ(tank.layerOf({2, 4, 0}), WallGeometry::beyond);
    EXPECT_EQ(tank.bounds().lo, (LatticeIndex{-1, -1, 0}));
    EXPECT_EQ(tank.bounds().hi, (LatticeIndex{5, 3, 0}));
}

TEST(BoxGeometry, obstacleOnTheFloor)
{
    const auto [particles, report] = generate(obstacle3D);
    ASSERT_EQ(report.regions.size(), 3u);
    // Tank index box 0..10 x 0..4 x 0..6: grown 15 x 9 x 9 less inside 9 x 3 x 6.
    EXPECT_EQ(report.regions[0].total(), 1053u);
    // Block 3 x 3 x 3 points less the 9 on the floor (the tank's wall): its centre is one
    // layer deep (dummy), the rest is its surface.
    EXPECT_EQ(report.regions[1][ParticleType::wall], 17u);
    EXPECT_EQ(report.regions[1][ParticleType::dummy], 1u);
    // Fluid: inside points with k 1..3 (9 x 3 x 3) less the block's 3 x 3 x 2 above the floor.
    EXPECT_EQ(report.regions[2][ParticleType::fluid], 63u);
    EXPECT_EQ(particles.size(), 1053u + 18u + 63u);
    EXPECT_EQ(particles.position.front(), Vector(0, 1, 2)); // origin - 2 l0 on every axis
}

TEST(BoxGeometry, fluidIsDroppedInsideAnObstacleBeyondItsLayers)
{
    // With one layer the block's centre is no particle, and no fluid either.
    const auto [particles, report] =
        generate(replaced(obstacle3D, "solid: inside", "solid: inside\n    layers: 1"));
    EXPECT_EQ(report.regions[1].total(), 17u);
    EXPECT_EQ(report.regions[1][ParticleType::dummy], 0u);
    EXPECT_EQ(report.regions[2][ParticleType::fluid], 63u);
    for (const auto& x : particles.position)
    {
        EXPECT_FALSE(x.isApprox(Vector(3.5, 3, 3.5))) << "particle in the block's solid";
    }
}

TEST(BoxGeometry, wallBeatsDummy)
{
    // A plate standing on the tank's left dummy layer: its surface points there become wall
    // particles, still counted for the tank that made them first.
    const std::string text = replaced(tank2D, "fluid:", R"(  - name: plate
    type: box
    min: [-1, 1]
    max: [0, 2]
    solid: inside
fluid:)");
    const auto [particles, report] = generate(text);
    EXPECT_EQ(report.regions[0].total(), 26u);
    EXPECT_EQ(report.regions[0][ParticleType::wall], 13u); // (-1, 1) and (-1, 2) upgraded
    EXPECT_EQ(report.regions[1].total(), 0u);              // every plate point was taken
    EXPECT_EQ(particles.size(), 30u);
}

TEST(BoxGeometry, facesWithinAHundredthOfASpacingSnap)
{
    const auto text =
        replaced(damBreak, "max: [0.584, 0.146, 0.584]", "max: [0.58405, 0.146, 0.584]");
    const auto report = generate(text).report;
    EXPECT_EQ(report.all().total(), 71495u);
}

TEST(BoxGeometry, registryListsBox)
{
    EXPECT_EQ(GeometryRegistry::standard().wallTypes(),
              (std::vector<std::string>{"box", "surface"}));
    EXPECT_EQ(GeometryRegistry::standard().fluidTypes(),
              (std::vector<std::string>{"box", "fill", "surface"}));
}

TEST(BoxGeometry, aRegisteredTypeIsUsedWithoutTouchingTheGenerator)
{
    //- A wall type that is one point of wall: enough to show that the registry is the only
    //  place a new geometry has to appear.
    struct PointWall : WallGeometry
    {
        PointWall(const Dictionary& dict, const Lattice& lattice)
            : WallGeometry(dict), at_(lattice.readIndex(dict, "at"))
        {
        }
        IndexBox bounds() const override { return {at_, at_}; }
        int layerOf(const LatticeIndex& index) const override
        {
            return index == at_ ? 0 : fluidSide;
        }
        LatticeIndex at_;
    };
    GeometryRegistry registry = GeometryRegistry::standard();
    registry.addWall("point", [](const Dictionary& dict, const Lattice& lattice)
                     { return std::make_unique<PointWall>(dict, lattice); });
    const std::string text =
        replaced(tank2D, "fluid:", "  - {name: pin, type: point, at: [1, 1]}\nfluid:");
    const auto result =
        ParticleGenerator(Dictionary::fromString(text, dictName), registry).generate();
    EXPECT_EQ(result.report.regions[1][ParticleType::wall], 1u);
    EXPECT_EQ(result.report.regions[2][ParticleType::fluid], 3u);
}
} // namespace mps::test
