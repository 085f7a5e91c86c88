// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/SurfaceGeometry.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/FillFluid.hpp"
#include "geometry/GeometryRegistry.hpp"
#include "geometry/readGmshSurface.hpp"

#include <algorithm>
#include <cmath>

namespace mps
{
namespace
{
//- Points this close to the surface (in l0) are on it: the same tolerance as Lattice gives a
//  box face off its lattice plane, so decimal input such as 0.584 = 80 * 0.0073 snaps.
constexpr Scalar onSurface = 0.01;
//- Largest lattice box sampled for one surface: beyond it the spacing is almost surely a slip.
constexpr std::size_t maxGridPoints = 400'000'000;

const std::vector<std::string> faceNames{"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

std::filesystem::path caseFolderOf(const Dictionary& dict)
{
    const auto folder = dict.file().parent_path();
    return folder.filename() == "system" ? folder.parent_path() : folder;
}

void requireThreeDimensions(const Dictionary& dict, const Lattice& lattice)
{
    if (lattice.dimension() != 3)
    {
        dict.error("type", "type 'surface' needs a 3D case (dimension: 3); a 2D case uses "
                           "type 'box'");
    }
}

//- The lattice box around the surface, grown by margin points on every side.
IndexBox latticeBoxAround(const Dictionary& dict, const TriangleSurface& surface,
                          const Lattice& lattice, int margin)
{
    IndexBox box;
    const Vector lo = surface.boundsMin(), hi = surface.boundsMax();
    std::size_t points = 1;
    for (int axis = 0; axis < 3; ++axis)
    {
        const Scalar a = (lo[axis] - lattice.origin()[axis]) / lattice.spacing();
        const Scalar b = (hi[axis] - lattice.origin()[axis]) / lattice.spacing();
        if (std::max(std::abs(a), std::abs(b)) > Lattice::maxIndex / 2)
        {
            dict.error("file", "the surface reaches " + std::string(axisName(axis)) + " = " +
                                   format("%.6g", std::abs(a) > std::abs(b) ? lo[axis]
                                                                            : hi[axis]) +
                                   ", too many spacings from the lattice origin");
        }
        box.lo[axis] = static_cast<int>(std::floor(a + onSurface)) - margin;
        box.hi[axis] = static_cast<int>(std::ceil(b - onSurface)) + margin;
        points *= static_cast<std::size_t>(box.hi[axis] - box.lo[axis] + 1);
    }
    if (points > maxGridPoints)
    {
        dict.error("file", "the surface spans " + std::to_string(points) +
                               " lattice points; check the spacing and the file's units (m)");
    }
    return box;
}

std::array<bool, 6> readOpenFaces(const Dictionary& dict)
{
    std::array<bool, 6> open{};
    if (!dict.found("open"))
    {
        return open;
    }
    for (const auto& face : dict.get<std::vector<std::string>>("open"))
    {
        const auto it = std::find(faceNames.begin(), faceNames.end(), face);
        if (it == faceNames.end())
        {
            dict.error("open", "unknown face '" + face + "'; valid faces are: " +
                                   joinWords(faceNames));
        }
        open[it - faceNames.begin()] = true;
    }
    return open;
}
} // namespace

TriangleSurface readClosedSurface(const Dictionary& dict, const Lattice& lattice)
{
    const auto name = dict.get<std::string>("file");
    const auto file = caseFolderOf(dict) / name;
    if (!isGmshSurfaceFile(file))
    {
        dict.error("file", "'" + name + "' is not a geometry file gmsh reads; valid "
                           "extensions are: " + gmshSurfaceExtensions());
    }
    if (!std::filesystem::is_regular_file(file))
    {
        dict.error("file", "no file '" + file.string() + "'");
    }
    const Scalar meshSize = dict.getOrDefault<double>("meshSize", 2 * lattice.spacing(),
                                                      positive());
    TriangleSurface surface;
    try
    {
        surface = readGmshSurface(file, meshSize);
    }
    catch (const Error& e)
    {
        dict.error("file", e.what());
    }
    surface.removeDegenerate();
    if (surface.triangles.empty())
    {
        dict.error("file", "'" + name + "' holds no surface triangles (a .msh saved with its "
                           "volume elements only: save its surface too, e.g. gmsh -3 -save_all, "
                           "or add a Physical Surface)");
    }
    const std::string problem = surface.closednessProblem();
    if (!problem.empty())
    {
        dict.error("file", "the surface of '" + name + "' is not closed, so it has no inside: " +
                               problem);
    }
    return surface;
}

SurfaceWall::SurfaceWall(const Dictionary& dict, const Lattice& lattice)
    : WallGeometry(dict),
      tank_(dict.getWord("solid", {"outside", "inside"}) == "outside"),
      clearance_(dict.getOrDefault<double>("clearance", 0.02, closedInterval(0, 0.5))),
      open_(readOpenFaces(dict))
{
    requireThreeDimensions(dict, lattice);
    surface_ = readClosedSurface(dict, lattice);
    grid_ = latticeBoxAround(dict, surface_, lattice, layers() + 1);
    bounds_ = tank_ ? grid_ : latticeBoxAround(dict, surface_, lattice, 0);
    classify(lattice);
}

void SurfaceWall::classify(const Lattice& lattice)
{
    const Scalar l0 = lattice.spacing();
    const Vector lo = surface_.boundsMin(), hi = surface_.boundsMax();
    const Scalar flat = onSurface * l0;
    std::vector<char> wallTriangle(surface_.triangles.size(), 1);
    for (std::size_t t = 0; t < surface_.triangles.size(); ++t)
    {
        for (int face = 0; face < 6; ++face)
        {
            const int axis = face / 2;
            const Scalar plane = face % 2 ? hi[axis] : lo[axis];
            bool inFace = open_[face];
            for (int k = 0; k < 3 && inFace; ++k)
            {
                inFace = std::abs(surface_.corner(t, k)[axis] - plane) <= flat;
            }
            wallTriangle[t] = wallTriangle[t] && !inFace;
        }
    }
    std::vector<char> openTriangle(wallTriangle.size());
    std::transform(wallTriangle.begin(), wallTriangle.end(), openTriangle.begin(),
                   [](char w) { return static_cast<char>(!w); });

    const SurfaceLattice sampled(surface_, lattice, grid_);
    const auto inside = sampled.inside();
    // Exact up to the deepest particle layer; points farther away are all alike (beyond, or
    // fluid side).
    const auto wallDistance = sampled.distance(wallTriangle, layers() * l0);
    const auto openDistance = sampled.distance(openTriangle, 2 * onSurface * l0);

    const auto pastOpenFace = [&](const Vector& x)
    {
        for (int face = 0; face < 6; ++face)
        {
            const int axis = face / 2;
            if (open_[face] && (face % 2 ? x[axis] > hi[axis] + onSurface * l0
                                         : x[axis] < lo[axis] - onSurface * l0))
            {
                return true;
            }
        }
        return false;
    };

    layer_.assign(inside.size(), fluidSide);
    std::vector<LatticeIndex> tooClose;
    Lattice::forEach(grid_, [&](const LatticeIndex& index)
    {
        const std::size_t at = sampled.offset(index);
        const Scalar d = wallDistance[at] / l0;
        const bool in = openDistance[at] < onSurface * l0 || inside[at];
        int& layer = layer_[at];
        const bool solidSide = tank_ ? !in : in;
        if (d < onSurface)
        {
            layer = 0;
        }
        else if (!solidSide)
        {
            if (d < clearance_)
            {
                layer = 0;
                tooClose.push_back(index);
            }
        }
        else if (pastOpenFace(lattice.point(index)) || d + onSurface >= layers())
        {
            layer = beyond;
        }
        else
        {
            layer = static_cast<int>(std::floor(d + onSurface));
        }
    });
    // The Euclidean distance is at most sqrt(3) times the max-norm distance.
    const auto feet =
        sampled.nearestPoints(wallTriangle, tooClose, std::sqrt(3.0) * clearance_ * l0);
    for (std::size_t p = 0; p < tooClose.size(); ++p)
    {
        surfaceParticle_.emplace(sampled.offset(tooClose[p]), feet[p]);
    }
}

std::size_t SurfaceWall::offset(const LatticeIndex& index) const
{
    return (static_cast<std::size_t>(index[2] - grid_.lo[2]) * (grid_.hi[1] - grid_.lo[1] + 1) +
            (index[1] - grid_.lo[1])) * (grid_.hi[0] - grid_.lo[0] + 1) +
           (index[0] - grid_.lo[0]);
}

int SurfaceWall::layerOf(const LatticeIndex& index) const
{
    if (!grid_.contains(index))
    {
        // Far from the surface: outside a tank is past its walls, outside an obstacle is fluid.
        return tank_ ? beyond : fluidSide;
    }
    return layer_[offset(index)];
}

std::optional<Vector> SurfaceWall::surfaceParticle(const LatticeIndex& index) const
{
    if (!grid_.contains(index))
    {
        return std::nullopt;
    }
    const auto it = surfaceParticle_.find(offset(index));
    return it == surfaceParticle_.end() ? std::nullopt : std::optional<Vector>(it->second);
}

SurfaceFluid::SurfaceFluid(const Dictionary& dict, const Lattice& lattice) : FluidRegion(dict)
{
    requireThreeDimensions(dict, lattice);
    const TriangleSurface surface = readClosedSurface(dict, lattice);
    grid_ = latticeBoxAround(dict, surface, lattice, 0);
    const SurfaceLattice sampled(surface, lattice, grid_);
    inside_ = sampled.inside();
    // Points on the surface belong to the region, as the faces of a box fluid do.
    const Scalar near = onSurface * lattice.spacing();
    const auto d = sampled.distance(std::vector<char>(surface.triangles.size(), 1), 2 * near);
    for (std::size_t at = 0; at < inside_.size(); ++at)
    {
        inside_[at] = inside_[at] || d[at] < near;
    }
}

bool SurfaceFluid::contains(const LatticeIndex& index) const
{
    if (!grid_.contains(index))
    {
        return false;
    }
    return inside_[(static_cast<std::size_t>(index[2] - grid_.lo[2]) *
                        (grid_.hi[1] - grid_.lo[1] + 1) +
                    (index[1] - grid_.lo[1])) * (grid_.hi[0] - grid_.lo[0] + 1) +
                   (index[0] - grid_.lo[0])] != 0;
}

void registerSurfaceGeometry(GeometryRegistry& registry)
{
    registry.addWall("surface", [](const Dictionary& dict, const Lattice& lattice)
                     { return std::make_unique<SurfaceWall>(dict, lattice); });
    registry.addFluid("surface", [](const Dictionary& dict, const Lattice& lattice)
                      { return std::make_unique<SurfaceFluid>(dict, lattice); });
    registry.addFluid("fill", [](const Dictionary& dict, const Lattice& lattice)
                      { return std::make_unique<FillFluid>(dict, lattice); });
}
} // namespace mps
