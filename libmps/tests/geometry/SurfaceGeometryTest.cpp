// SPDX-License-Identifier: GPL-3.0-or-later
// Walls and fluid from geometry files (type surface, fill): the .geo tank is the box tank, and
// around an STL sphere and cylinder the layers, the fluid clearance and the number density
// are what SurfaceGeometry.hpp promises.
#include "GeometryTestCase.hpp"
#include "SurfaceTestFiles.hpp"

#include "kernel/ReferenceValues.hpp"
#include "neighbour/CellList.hpp"
#include "neighbour/NeighbourList.hpp"
#include "operators/numberDensity.hpp"

#include <cmath>
#include <iostream>

namespace mps::test
{
namespace
{
const Scalar sqrt3 = std::sqrt(3.0);

std::string surfaceTank(const std::filesystem::path& file)
{
    return "  - name: tank\n    type: surface\n    file: " + file.string() +
           "\n    solid: outside\n    layers: 3\n    open: [zMax]\n";
}

//- The damBreak dictionary with its box tank replaced by walls (text of the `walls` list).
std::string withWalls(const std::string& walls)
{
    const auto from = std::string(damBreak).find("walls:\n") + 7;
    const auto to = std::string(damBreak).find("fluid:\n");
    return std::string(damBreak).substr(0, from) + walls + std::string(damBreak).substr(to);
}

//- Number density of every particle with its neighbours within re (in units of l0).
std::vector<Scalar> numberDensities(const Particles& particles, Scalar l0, Scalar re)
{
    CellList cells;
    cells.build(particles.position, re * l0, 3);
    NeighbourList list;
    const std::vector<char> all(particles.size(), 1);
    list.build(particles.position, cells, re * l0, all);
    std::vector<Scalar> n(particles.size(), 0);
    numberDensity(list, re * l0, all, n);
    return n;
}

//- A 20 l0 cube tank (l0 = 0.01) around an obstacle of file; fluid fills the tank.
std::string obstacleCase(const std::filesystem::path& obstacle, const std::string& extra = "")
{
    return R"(dimension: 3
spacing: 0.01
walls:
  - name: tank
    type: box
    min: [0, 0, 0]
    max: [0.4, 0.4, 0.4]
    solid: outside
  - name: obstacle
    type: surface
    file: )" + obstacle.string() + "\n    solid: inside\n" + extra + R"(fluid:
  - name: water
    type: box
    min: [0, 0, 0]
    max: [0.4, 0.4, 0.4]
)";
}

//- Signed depth into the solid (positive inside) of a sphere and a finite z-cylinder.
struct Sphere
{
    Vector c;
    Scalar R;
    Scalar depth(const Vector& x) const { return R - (x - c).norm(); }
};

struct Cylinder
{
    Vector base;
    Scalar R, H;
    Scalar depth(const Vector& x) const
    {
        const Scalar r = std::hypot(x[0] - base[0], x[1] - base[1]);
        const Scalar z = x[2] - base[2];
        const Scalar radial = R - r, axial = std::min(z, H - z);
        if (radial >= 0 && axial >= 0)
        {
            return std::min(radial, axial);
        }
        return -std::hypot(std::min(radial, 0.0), std::min(axial, 0.0));
    }
};

//- Smallest distance between two particles, searched up to limit (limit if none is closer).
Scalar closestPair(const Particles& particles, Scalar limit)
{
    CellList cells;
    cells.build(particles.position, limit, 3);
    NeighbourList list;
    const std::vector<char> all(particles.size(), 1);
    list.build(particles.position, cells, limit, all);
    Scalar closest = limit;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        for (const auto& neighbour : list[i])
        {
            closest = std::min(closest, neighbour.r);
        }
    }
    return closest;
}

//- The layer and clearance promises of SurfaceGeometry.hpp for one obstacle, with chord the
//  largest distance of the triangles from the analytic surface.
template<class Solid>
void expectLayersAndClearance(const Solid& solid, const std::filesystem::path& file, Scalar chord)
{
    const Scalar l0 = 0.01, tol = 0.01 * sqrt3 * l0 + chord;
    for (const Scalar clearance : {0.0, 0.25})
    {
        const auto text =
            obstacleCase(file, "    clearance: " + std::to_string(clearance) + "\n");
        const auto [particles, report] = generate(text);
        ASSERT_EQ(report.regions.size(), 3u);
        std::size_t obstacleParticles = 0, onSurface = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const Vector& x = particles.position[i];
            const Scalar depth = solid.depth(x);
            if (particles.isFluid(i))
            {
                // Outside, and not nearer than clearance l0 (max norm <= Euclidean).
                ASSERT_LT(depth, -clearance * l0 + tol) << x.transpose();
                continue;
            }
            if (x.minCoeff() < 0.05 || x.maxCoeff() > 0.35)
            {
                continue; // tank walls
            }
            ++obstacleParticles;
            // In the solid or on its surface, and within the layer depth: the max-norm layer k
            // lies k..sqrt(3)(k+1) l0 deep.
            ASSERT_GT(depth, -tol) << x.transpose();
            if (particles.type[i] == ParticleType::wall)
            {
                ASSERT_LT(depth, sqrt3 * l0 + tol) << x.transpose();
                onSurface += depth < tol ? 1 : 0;
            }
            else
            {
                ASSERT_GT(depth, 0.99 * l0 - tol) << x.transpose();
                ASSERT_LT(depth, sqrt3 * 3 * l0 + tol) << x.transpose();
            }
        }
        EXPECT_EQ(obstacleParticles, report.regions[1].total());
        // Every dropped fluid point has its wall particle on the surface; with no clearance
        // nothing is dropped.
        EXPECT_EQ(report.regions[1].onSurface, report.regions[2].droppedNearWalls);
        EXPECT_GE(onSurface, report.regions[1].onSurface);
        if (clearance == 0)
        {
            EXPECT_EQ(report.regions[2].droppedNearWalls, 0u);
        }
        else
        {
            EXPECT_GT(report.regions[2].droppedNearWalls, 100u);
        }
        // A particle on the surface stands at least 0.5 l0 from every other particle.
        EXPECT_GE(closestPair(particles, 0.5 * l0), 0.5 * l0);
        // Complete: every lattice point less than 3 l0 (Euclidean) inside is a particle, and
        // every point outside beyond the clearance is fluid: the lattice has no holes there.
        std::size_t expected = 0;
        for (int i = 5; i <= 35; ++i)
            for (int j = 5; j <= 35; ++j)
                for (int k = 5; k <= 35; ++k)
                {
                    const Scalar depth = solid.depth(Vector(i, j, k) * l0);
                    expected += depth > tol && depth < 3 * l0 - tol ? 1 : 0;
                }
        EXPECT_GE(obstacleParticles, expected);
        EXPECT_LE(obstacleParticles, expected * 2);
    }
}
} // namespace

TEST(SurfaceGeometry, geoTankIsTheBoxTankExactly)
{
    const auto dir = freshFolder("geoTank");
    writeText(dir / "tank.geo", geoBox(Vector(0, 0, 0), Vector(0.584, 0.146, 0.584)));
    const auto box = generate(damBreak).particles;
    const auto [particles, report] = generate(withWalls(surfaceTank(dir / "tank.geo")));
    ASSERT_EQ(particles.size(), 71495u);
    EXPECT_EQ(count(particles, ParticleType::fluid), 15200u);
    EXPECT_EQ(count(particles, ParticleType::wall), 17701u);
    EXPECT_EQ(particles.type, box.type);
    ASSERT_EQ(particles.position.size(), box.position.size());
    for (std::size_t i = 0; i < box.size(); ++i)
    {
        ASSERT_LT((particles.position[i] - box.position[i]).norm(), 1e-12) << i;
    }
}

TEST(SurfaceGeometry, sphereLayersAndClearance)
{
    const auto dir = freshFolder("sphere");
    const Sphere sphere{Vector(0.2013, 0.1987, 0.2031), 0.1};
    const int rings = 32, segments = 64;
    writeStl(dir / "sphere.stl", sphereTriangles(sphere.c, sphere.R, rings, segments));
    const Scalar chord = sphere.R * (1 - std::cos(std::numbers::pi / rings));
    expectLayersAndClearance(sphere, dir / "sphere.stl", chord);
}

TEST(SurfaceGeometry, cylinderLayersAndClearance)
{
    const auto dir = freshFolder("cylinder");
    const Cylinder cylinder{Vector(0.2017, 0.1983, 0.1042), 0.1, 0.2};
    const int segments = 256;
    writeStl(dir / "cylinder.stl",
             cylinderTriangles(cylinder.base, cylinder.R, cylinder.H, segments));
    const Scalar chord = cylinder.R * (1 - std::cos(std::numbers::pi / segments));
    expectLayersAndClearance(cylinder, dir / "cylinder.stl", chord);
}

TEST(SurfaceGeometry, numberDensityNextToFlatAndCurvedWalls)
{
    const Scalar l0 = 0.01, re = 2.1;
    const Scalar n0 = latticeNumberDensity(3, 1.0, re);
    const auto dir = freshFolder("numberDensity");
    writeText(dir / "tank.geo", geoBox(Vector(0, 0, 0), Vector(0.4, 0.4, 0.4)));
    const Sphere sphere{Vector(0.2013, 0.1987, 0.2031), 10 * l0};
    writeStl(dir / "sphere.stl", sphereTriangles(sphere.c, sphere.R, 32, 64));
    auto text = replaced(obstacleCase(dir / "sphere.stl"), "type: box", "type: surface");
    text = replaced(text, "min: [0, 0, 0]\n    max: [0.4, 0.4, 0.4]\n    solid: outside",
                    "file: " + (dir / "tank.geo").string() + "\n    solid: outside");
    const auto [particles, report] = generate(text);
    // The default clearance (0.02 l0) drops a few fluid points next to the sphere.
    EXPECT_GT(report.regions[2].droppedNearWalls, 0u);
    const auto n = numberDensities(particles, l0, re);
    std::size_t flat = 0, curved = 0;
    Scalar worstFlat = 0, worstCurved = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const Vector& x = particles.position[i];
        if (!particles.isFluid(i))
        {
            continue;
        }
        const Scalar deviation = std::abs(n[i] - n0) / n0;
        if (std::abs(x[2] - l0) < 1e-9 && (x - sphere.c).norm() > sphere.R + 3 * l0 &&
            x.head<2>().minCoeff() > 3 * l0 && x.head<2>().maxCoeff() < 0.4 - 3 * l0)
        {
            ++flat; // first fluid layer on the floor
            worstFlat = std::max(worstFlat, deviation);
        }
        if (-sphere.depth(x) < 2 * l0)
        {
            ++curved; // within 2 l0 of the sphere of radius 10 l0
            worstCurved = std::max(worstCurved, deviation);
        }
    }
    EXPECT_GT(flat, 500u);
    EXPECT_GT(curved, 1000u);
    EXPECT_LT(worstFlat, 0.01);
    EXPECT_LT(worstCurved, 0.05);
    std::cout << "worst |n - n0| / n0: flat floor " << worstFlat << ", sphere of radius 10 l0 "
              << worstCurved << '\n';
}

//- n0 less what a fluid particle at height h (in l0) above a plane of lattice neighbours
//  loses when that plane is moved delta farther away: the exact lattice sum.
Scalar numberDensityWithPlaneMoved(Scalar re, Scalar h, Scalar delta)
{
    const auto w = [&](Scalar r) { return r < re ? re / r - 1 : 0.0; };
    Scalar n = latticeNumberDensity(3, 1.0, re);
    for (int i = -3; i <= 3; ++i)
    {
        for (int j = -3; j <= 3; ++j)
        {
            n += w(std::sqrt(i * i + j * j + (h + delta) * (h + delta))) -
                 w(std::sqrt(i * i + j * j + h * h));
        }
    }
    return n;
}

TEST(SurfaceGeometry, numberDensityNextToAFlatWallOffTheLattice)
{
    // A slab obstacle whose top face lies offset l0 below the lattice plane z = 6 l0. Beyond
    // the clearance nothing is dropped and the lattice is complete: n = n0. Within it the
    // plane z = 6 l0 is dropped and its wall particles stand on the face, offset lower: the
    // fluid above has the lattice sum with that plane moved, within 1 % of n0 at the default
    // clearance (0.02 l0) wherever the face lies, and 2.3 % off at clearance 0.1.
    const Scalar l0 = 0.01, re = 2.1;
    const Scalar n0 = latticeNumberDensity(3, 1.0, re);
    const auto dir = freshFolder("flatOffLattice");
    struct Setting
    {
        Scalar offset, clearance, bound;
    };
    for (const auto& [offset, clearance, bound] : {Setting{0.3, 0.02, 0.01},
                                                    Setting{0.05, 0.02, 0.01},
                                                    Setting{0.015, 0.02, 0.01},
                                                    Setting{0.05, 0.1, 0.05}})
    {
        writeText(dir / "slab.geo",
                  geoBox(Vector(0, 0, 0), Vector(0.2, 0.2, 0.06 - offset * l0)));
        // A 20 l0 x 20 l0 x 12 l0 tank (obstacleCase's, cut down to keep the test quick).
        auto text =
            obstacleCase(dir / "slab.geo", "    clearance: " + std::to_string(clearance) + "\n");
        text = replaced(text, "max: [0.4, 0.4, 0.4]\n    solid: outside",
                        "max: [0.2, 0.2, 0.12]\n    solid: outside");
        text = replaced(text, "max: [0.4, 0.4, 0.4]\n", "max: [0.2, 0.2, 0.12]\n");
        const auto [particles, report] = generate(text);
        const bool dropped = offset < clearance;
        // The plane z = 6 l0 inside the tank's walls: 19 x 19 points.
        EXPECT_EQ(report.regions[2].droppedNearWalls, dropped ? 19u * 19 : 0u) << offset;
        const auto n = numberDensities(particles, l0, re);
        std::size_t checked = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const Vector& x = particles.position[i];
            const Scalar h = x[2] / l0 - (dropped ? 6 : 5);
            if (!particles.isFluid(i) || h > 2.5 || x.head<2>().minCoeff() < 4 * l0 ||
                x.head<2>().maxCoeff() > 0.2 - 4 * l0)
            {
                continue;
            }
            ++checked;
            const Scalar expected = dropped ? numberDensityWithPlaneMoved(re, h, offset) : n0;
            ASSERT_NEAR(n[i], expected, 1e-9 * n0) << offset << ": " << x.transpose();
            ASSERT_NEAR(n[i], n0, bound * n0) << offset << ": " << x.transpose();
        }
        EXPECT_GT(checked, 2 * 11u * 11u);
    }
}

TEST(SurfaceGeometry, fillFromSeedUpToLevelIsTheBoxBelowTheLevel)
{
    const auto fill = replaced(damBreak, "type: box\n    min: [0, 0, 0]\n    max: [0.146, "
                                         "0.146, 0.292]",
                               "type: fill\n    seed: [0.3, 0.07, 0.1]\n    level: 0.292");
    const auto box = replaced(damBreak, "max: [0.146, 0.146, 0.292]", "max: [0.584, 0.146, 0.292]");
    const auto a = generate(fill).particles;
    const auto b = generate(box).particles;
    EXPECT_EQ(count(a, ParticleType::fluid), 79u * 19 * 40);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.type, b.type);
}

TEST(SurfaceGeometry, fillDropsThePointsWithinTheClearanceAsABoxDoes)
{
    const auto dir = freshFolder("fillClearance");
    writeStl(dir / "cylinder.stl",
             cylinderTriangles(Vector(0.2017, 0.1983, 0), 0.1, 0.2, 64));
    // The tank full of water, as a box and as a fill from a seed.
    const auto box = obstacleCase(dir / "cylinder.stl", "    clearance: 0.25\n");
    const auto fill = replaced(box, "  - name: water\n    type: box\n    min: [0, 0, 0]\n"
                                    "    max: [0.4, 0.4, 0.4]",
                               "  - name: water\n    type: fill\n    seed: [0.05, 0.05, 0.05]");
    const auto [a, aReport] = generate(box);
    const auto [b, bReport] = generate(fill);
    EXPECT_GT(aReport.regions[2].droppedNearWalls, 100u);
    EXPECT_EQ(bReport.regions[2].droppedNearWalls, aReport.regions[2].droppedNearWalls);
    EXPECT_EQ(b.position, a.position);
    EXPECT_EQ(b.type, a.type);
}

TEST(SurfaceGeometry, surfaceFluidRegionFromClosedGeometry)
{
    const auto dir = freshFolder("surfaceFluid");
    writeText(dir / "column.geo", geoBox(Vector(0, 0, 0), Vector(0.146, 0.146, 0.292)));
    const auto text = replaced(damBreak, "type: box\n    min: [0, 0, 0]\n    max: [0.146, "
                                         "0.146, 0.292]",
                               "type: surface\n    file: " + (dir / "column.geo").string());
    const auto a = generate(text).particles;
    const auto b = generate(damBreak).particles;
    EXPECT_EQ(count(a, ParticleType::fluid), 15200u);
    EXPECT_EQ(a.position, b.position);
}
} // namespace mps::test
