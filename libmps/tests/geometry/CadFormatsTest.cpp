// SPDX-License-Identifier: GPL-3.0-or-later
// Walls from .msh, .brep and .step files made here through the gmsh API with the
// OpenCASCADE kernel (Debian 12: gmsh 4.8.4 on OCC 7.6.3): a box tank gives the box
// generator's particles exactly, and a cylinder gives the same particles from all three
// formats, within its layer depth of the analytic surface.
#include "GeometryTestCase.hpp"
#include "SurfaceTestFiles.hpp"

#include <gmsh.h>

#include <cmath>

namespace mps::test
{
namespace
{
const Scalar sqrt3 = std::sqrt(3.0);

//- The paper's damBreak tank and column at L/10, with its walls from text.
std::string damBreakCoarse(const std::string& walls)
{
    return "dimension: 3\nspacing: 0.0146\nwalls:\n" + walls + R"(fluid:
  - name: column
    type: box
    min: [0, 0, 0]
    max: [0.146, 0.146, 0.292]
)";
}

const char* const boxTank = R"(  - name: tank
    type: box
    min: [0, 0, 0]
    max: [0.584, 0.146, 0.584]
    solid: outside
    open: [zMax]
)";

std::string surfaceWall(const std::string& name, const std::filesystem::path& file,
                        const std::string& solid)
{
    return "  - name: " + name + "\n    type: surface\n    file: " + file.string() +
           "\n    solid: " + solid + "\n" + (solid == "outside" ? "    open: [zMax]\n" : "");
}

//- Writes the OCC model made by build as dir/name.brep, .step and (meshed in 2D with the
//  options readGmshSurface uses for meshSize) .msh.
template<class Build>
void writeCad(const std::filesystem::path& dir, const std::string& name, Scalar meshSize,
              Build build)
{
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::model::add(name);
    build();
    gmsh::model::occ::synchronize();
    gmsh::write((dir / (name + ".brep")).string());
    gmsh::write((dir / (name + ".step")).string());
    gmsh::option::setNumber("Mesh.MeshSizeMax", meshSize);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 48);
    gmsh::model::mesh::generate(2);
    gmsh::write((dir / (name + ".msh")).string());
    gmsh::finalize();
}

void expectSameParticles(const Particles& a, const Particles& b, const std::string& what)
{
    ASSERT_EQ(a.size(), b.size()) << what;
    EXPECT_EQ(a.type, b.type) << what;
    for (std::size_t i = 0; i < a.size(); ++i)
    {
        ASSERT_LT((a.position[i] - b.position[i]).norm(), 1e-12) << what << " particle " << i;
    }
}
} // namespace

TEST(CadFormats, boxTankFromMshBrepAndStepIsTheBoxTank)
{
    const auto dir = freshFolder("cadTank");
    writeCad(dir, "tank", 2 * 0.0146,
             [] { gmsh::model::occ::addBox(0, 0, 0, 0.584, 0.146, 0.584); });
    const auto box = generate(damBreakCoarse(boxTank)).particles;
    EXPECT_EQ(count(box, ParticleType::fluid), 10u * 9 * 20);
    for (const char* ext : {".msh", ".brep", ".step"})
    {
        const auto file = dir / (std::string("tank") + ext);
        const auto particles = generate(damBreakCoarse(surfaceWall("tank", file, "outside")))
                                   .particles;
        expectSameParticles(particles, box, ext);
    }
}

TEST(CadFormats, cylinderFromMshBrepAndStepWithinItsLayers)
{
    const Scalar l0 = 0.0146, R = 0.03, H = 0.12;
    const Vector base(0.35, 0.073, 0);
    const auto dir = freshFolder("cadCylinder");
    writeCad(dir, "cylinder", 2 * l0,
             [&] { gmsh::model::occ::addCylinder(base[0], base[1], 0, 0, 0, H, R); });
    const auto depth = [&](const Vector& x)
    {
        const Scalar radial = R - std::hypot(x[0] - base[0], x[1] - base[1]);
        const Scalar axial = std::min(x[2], H - x[2]);
        return radial >= 0 && axial >= 0
                   ? std::min(radial, axial)
                   : -std::hypot(std::min(radial, 0.0), std::min(axial, 0.0));
    };
    // Curvature meshing: 48 segments round the circle, chord R (1 - cos(pi/48)).
    const Scalar tol = 0.01 * sqrt3 * l0 + R * (1 - std::cos(std::numbers::pi / 48));
    Particles first;
    for (const char* ext : {".brep", ".step", ".msh"})
    {
        const auto file = dir / (std::string("cylinder") + ext);
        const auto [particles, report] =
            generate(damBreakCoarse(std::string(boxTank) + surfaceWall("cylinder", file,
                                                                       "inside")));
        ASSERT_EQ(report.regions.size(), 3u);
        EXPECT_GT(report.regions[1].total(), 100u) << ext;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const Vector& x = particles.position[i];
            const Scalar d = depth(x);
            if (particles.isFluid(i))
            {
                // Off the surface by the default clearance, 0.02 l0.
                ASSERT_LT(d, -0.02 * l0 + tol) << ext << ' ' << x.transpose();
            }
            else if (d > -2 * l0 && x[2] > 0.5 * l0)
            {
                // Off the tank floor: a cylinder particle, in the solid within 3 layers.
                ASSERT_GT(d, -tol) << ext << ' ' << x.transpose();
                ASSERT_LT(d, sqrt3 * 3 * l0 + tol) << ext << ' ' << x.transpose();
            }
        }
        if (first.size() == 0)
        {
            first = particles;
        }
        else
        {
            expectSameParticles(particles, first, ext);
        }
    }
}

TEST(CadFormats, mshWithVolumeElementsOnlyIsAnErrorSayingSo)
{
    const auto dir = freshFolder("cadVolumeOnly");
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::model::add("volume");
    gmsh::model::occ::addBox(0.2, 0.05, 0, 0.05, 0.05, 0.05);
    gmsh::model::occ::synchronize();
    gmsh::model::addPhysicalGroup(3, {1});
    gmsh::option::setNumber("Mesh.MeshSizeMax", 0.03);
    gmsh::model::mesh::generate(3);
    gmsh::write((dir / "volume.msh").string());
    gmsh::finalize();
    const auto text =
        damBreakCoarse(std::string(boxTank) + surfaceWall("block", dir / "volume.msh", "inside"));
    expectInputError(text, "'walls[1].file'", lineOf(text, "volume.msh"),
                     "holds no surface triangles");
}
} // namespace mps::test
