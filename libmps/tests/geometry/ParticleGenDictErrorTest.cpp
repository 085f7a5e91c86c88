// SPDX-License-Identifier: GPL-3.0-or-later
// Every mistake in system/particleGenDict stops the generator with the file, the line and the
// key (SPEC section 2).
#include "GeometryTestCase.hpp"

namespace mps::test
{
TEST(ParticleGenDictErrors, nonPositiveSpacing)
{
    for (const std::string spacing : {"0", "-0.0073"})
    {
        const auto text = replaced(damBreak, "spacing: 0.0073", "spacing: " + spacing);
        expectInputError(text, "'spacing'", 2, "a number > 0");
    }
}

TEST(ParticleGenDictErrors, emptyFluidRegion)
{
    // A column entirely beyond the open top of the tank.
    const auto text = replaced(damBreak, "min: [0, 0, 0]\n    max: [0.146, 0.146, 0.292]",
                               "min: [0, 0, 0.6059]\n    max: [0.146, 0.146, 0.6132]");
    expectInputError(text, "'fluid[0]'", lineOf(damBreak, "- name: column"),
                     "fluid region 'column' holds no lattice points");
}

TEST(ParticleGenDictErrors, fluidRegionInsideTheWallLayers)
{
    const auto text = replaced(damBreak, "min: [0, 0, 0]\n    max: [0.146, 0.146, 0.292]",
                               "min: [-0.0146, 0, 0]\n    max: [0, 0.146, 0.292]");
    expectInputError(text, "'fluid[0]'", lineOf(damBreak, "- name: column"),
                     "fluid region 'column' holds no lattice points");
}

TEST(ParticleGenDictErrors, unknownWallType)
{
    const auto text = replaced(damBreak, "type: box", "type: cylinder");
    expectInputError(text, "'walls[0].type'", lineOf(damBreak, "type: box"),
                     "valid type names are: box");
}

TEST(ParticleGenDictErrors, faceOffTheLattice)
{
    const auto text =
        replaced(damBreak, "max: [0.584, 0.146, 0.584]", "max: [0.584, 0.1465, 0.584]");
    expectInputError(text, "'walls[0].max'", lineOf(damBreak, "max: [0.584"),
                     "the nearest valid value is y = 0.146");
}

TEST(ParticleGenDictErrors, unknownSolid)
{
    const auto text = replaced(damBreak, "solid: outside", "solid: outer");
    expectInputError(text, "'walls[0].solid'", lineOf(damBreak, "solid:"), "outside inside");
}

TEST(ParticleGenDictErrors, unknownOpenFace)
{
    const auto text = replaced(damBreak, "open: [zMax]", "open: [top]");
    expectInputError(text, "'walls[0].open'", lineOf(damBreak, "open:"),
                     "unknown face 'top'; valid faces are: xMin xMax yMin yMax zMin zMax");
}

TEST(ParticleGenDictErrors, zFacesDoNotExistIn2D)
{
    const std::string text = R"(dimension: 2
spacing: 1
walls:
  - {name: tank, type: box, min: [0, 0], max: [4, 4], solid: outside, open: [zMax]}
fluid:
  - {name: pool, type: box, min: [0, 0], max: [2, 2]}
)";
    expectInputError(text, "'walls[0].open'", 4, "valid faces are: xMin xMax yMin yMax");
}

TEST(ParticleGenDictErrors, layersBelowOne)
{
    const auto text = replaced(damBreak, "layers: 3", "layers: 0");
    expectInputError(text, "'walls[0].layers'", lineOf(damBreak, "layers:"), "from 1 to");
}

TEST(ParticleGenDictErrors, minNotBelowMax)
{
    const auto text = replaced(damBreak, "max: [0.146, 0.146, 0.292]", "max: [0.146, 0, 0.292]");
    expectInputError(text, "'fluid[0].max'", lineOf(damBreak, "max: [0.146"),
                     "expected max > min on every axis, found y");
}

TEST(ParticleGenDictErrors, pointWithTheWrongNumberOfComponents)
{
    const auto text = replaced(damBreak, "origin: [0, 0, 0]", "origin: [0, 0]");
    expectInputError(text, "'origin'", 3, "expected [x, y, z] in a 3D case");
}

TEST(ParticleGenDictErrors, dimensionOtherThanTwoOrThree)
{
    expectInputError(replaced(damBreak, "dimension: 3", "dimension: 1"), "'dimension'", 1,
                     "2 or 3");
}

TEST(ParticleGenDictErrors, unknownKey)
{
    const auto text = replaced(damBreak, "layers: 3", "layer: 3");
    expectInputError(text, "'walls[0].layer'", lineOf(damBreak, "layers:"),
                     "did you mean 'layers'");
}

TEST(ParticleGenDictErrors, missingFluid)
{
    const std::string text = damBreak;
    expectInputError(text.substr(0, text.find("fluid:")), "'fluid'", 1,
                     "expected a list of dictionaries");
}

TEST(ParticleGenDictErrors, duplicateRegionName)
{
    const auto text = replaced(damBreak, "name: column", "name: tank");
    expectInputError(text, "'fluid[0].name'", lineOf(damBreak, "name: column"), "used twice");
}
} // namespace mps::test
