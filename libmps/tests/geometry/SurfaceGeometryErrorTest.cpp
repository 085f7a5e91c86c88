// SPDX-License-Identifier: GPL-3.0-or-later
// Geometry files that cannot make particles stop the generator with the file, the line, the
// key and what is wrong; mpsParticleGen then writes nothing.
#include "GeometryTestCase.hpp"
#include "SurfaceTestFiles.hpp"

#include <cstdlib>

namespace mps::test
{
namespace
{
std::string sphereObstacleCase(const std::filesystem::path& stl, const std::string& fluid)
{
    return R"(dimension: 3
spacing: 0.01
walls:
  - name: tank
    type: box
    min: [0, 0, 0]
    max: [0.4, 0.4, 0.4]
    solid: outside
  - name: ball
    type: surface
    file: )" + stl.string() + R"(
    solid: inside
fluid:
)" + fluid;
}

const char* const waterBox = R"(  - name: water
    type: box
    min: [0, 0, 0]
    max: [0.4, 0.4, 0.4]
)";

std::vector<StlTriangle> ball() { return sphereTriangles(Vector(0.2, 0.2, 0.2), 0.1, 16, 32); }
} // namespace

TEST(SurfaceGeometryErrors, stlWithAHoleNamesItsBoundaryEdges)
{
    const auto dir = freshFolder("hole");
    auto tris = ball();
    tris.erase(tris.begin() + 40);
    writeStl(dir / "ball.stl", tris);
    const auto text = sphereObstacleCase(dir / "ball.stl", waterBox);
    expectInputError(text, "'walls[1].file'", lineOf(text, "file:"), "is not closed");
    expectInputError(text, "'walls[1].file'", lineOf(text, "file:"),
                     "3 boundary edges (edges of only one triangle) and 0 non-manifold edges "
                     "(edges of three or more), e.g. at (");
}

TEST(SurfaceGeometryErrors, clearanceOutsideItsRange)
{
    const auto dir = freshFolder("clearance");
    writeStl(dir / "ball.stl", ball());
    for (const char* clearance : {"0.6", "-0.1"})
    {
        const auto text = replaced(sphereObstacleCase(dir / "ball.stl", waterBox),
                                   "    solid: inside\n",
                                   "    solid: inside\n    clearance: " + std::string(clearance) +
                                       "\n");
        expectInputError(text, "'walls[1].clearance'", lineOf(text, "clearance:"),
                         "a number in [0, 0.5]");
    }
}

TEST(SurfaceGeometryErrors, missingFile)
{
    const auto dir = freshFolder("missing");
    const auto text = sphereObstacleCase(dir / "nothere.stl", waterBox);
    expectInputError(text, "'walls[1].file'", lineOf(text, "file:"), "no file '");
}

TEST(SurfaceGeometryErrors, unknownExtension)
{
    const auto dir = freshFolder("extension");
    writeText(dir / "ball.obj", "v 0 0 0\n");
    const auto text = sphereObstacleCase(dir / "ball.obj", waterBox);
    expectInputError(text, "'walls[1].file'", lineOf(text, "file:"),
                     "valid extensions are: .stl .msh");
}

TEST(SurfaceGeometryErrors, emptyFluidRegionInsideTheSolid)
{
    const auto dir = freshFolder("emptyFluid");
    writeStl(dir / "ball.stl", ball());
    writeText(dir / "drop.geo", geoBox(Vector(0.18, 0.18, 0.18), Vector(0.22, 0.22, 0.22)));
    const std::string fluid = "  - name: drop\n    type: surface\n    file: " +
                              (dir / "drop.geo").string() + "\n";
    const auto text = sphereObstacleCase(dir / "ball.stl", fluid);
    expectInputError(text, "'fluid[0]'", lineOf(text, "- name: drop"),
                     "fluid region 'drop' holds no lattice points");
}

TEST(SurfaceGeometryErrors, nonPositiveSpacing)
{
    const auto dir = freshFolder("spacing");
    writeStl(dir / "ball.stl", ball());
    for (const std::string spacing : {"0", "-0.01"})
    {
        const auto text = replaced(sphereObstacleCase(dir / "ball.stl", waterBox),
                                   "spacing: 0.01", "spacing: " + spacing);
        expectInputError(text, "'spacing'", 2, "a number > 0");
    }
}

TEST(SurfaceGeometryErrors, fillThatLeaksOutOfTheWalls)
{
    const auto text = replaced(damBreak, "type: box\n    min: [0, 0, 0]\n    max: [0.146, "
                                         "0.146, 0.292]",
                               "type: fill\n    seed: [0.3, 0.07, 0.1]");
    // No level: the tank is open at the top, and the fill stops there (past the open face is
    // outside the walls), so this is fine ...
    EXPECT_EQ(count(generate(text).particles, ParticleType::fluid), 79u * 19 * 80);
    // ... but without the tank there is nothing to hold it.
    const auto obstacleOnly =
        replaced(replaced(replaced(text, "solid: outside", "solid: inside"), "    open: [zMax]\n",
                          ""),
                 "seed: [0.3,", "seed: [0.7,");
    expectInputError(obstacleOnly, "'fluid[0].seed'", lineOf(obstacleOnly, "seed:"),
                     "leaks out of the walls");
}

TEST(SurfaceGeometryErrors, surfaceWallsNeedThreeDimensions)
{
    const std::string text = R"(dimension: 2
spacing: 0.01
walls:
  - {name: ball, type: surface, file: ball.stl, solid: inside}
fluid:
  - {name: pool, type: box, min: [0, 0], max: [0.1, 0.1]}
)";
    expectInputError(text, "'walls[0].type'", 4, "needs a 3D case");
}

TEST(SurfaceGeometryErrors, mpsParticleGenWritesNothingOnAnError)
{
    const std::filesystem::path app = std::string(MPS_BINARY_DIR) + "/bin/mpsParticleGen";
    if (!std::filesystem::exists(app))
    {
        GTEST_SKIP() << "mpsParticleGen is not built";
    }
    const auto dir = freshFolder("nothingWritten");
    std::filesystem::create_directories(dir / "system");
    std::filesystem::create_directories(dir / "constant/geometry");
    auto tris = ball();
    tris.pop_back();
    writeStl(dir / "constant/geometry/ball.stl", tris);
    writeText(dir / "system/particleGenDict",
              sphereObstacleCase("constant/geometry/ball.stl", waterBox));
    const std::string command = app.string() + " -case " + dir.string() + " > " +
                                (dir / "log").string() + " 2>&1";
    EXPECT_NE(std::system(command.c_str()), 0);
    std::ifstream log(dir / "log");
    const std::string text((std::istreambuf_iterator<char>(log)), {});
    EXPECT_NE(text.find("particleGenDict:11:"), std::string::npos) << text;
    EXPECT_NE(text.find("is not closed"), std::string::npos) << text;
    EXPECT_FALSE(std::filesystem::exists(dir / "0"));
    EXPECT_FALSE(std::filesystem::exists(dir / "particles.pvd"));
}
} // namespace mps::test
