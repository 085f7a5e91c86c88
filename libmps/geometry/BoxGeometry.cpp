// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/BoxGeometry.hpp"

#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/GeometryRegistry.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace mps
{
namespace
{
const std::vector<std::string> faceNames{"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};

std::array<bool, 6> readOpenFaces(const Dictionary& dict, int dimension)
{
    std::array<bool, 6> open{};
    if (!dict.found("open"))
    {
        return open;
    }
    const std::vector<std::string> valid(faceNames.begin(), faceNames.begin() + 2 * dimension);
    for (const auto& face : dict.get<std::vector<std::string>>("open"))
    {
        const auto it = std::find(valid.begin(), valid.end(), face);
        if (it == valid.end())
        {
            dict.error("open", "unknown face '" + face + "'; valid faces are: " +
                                   joinWords(valid));
        }
        open[it - valid.begin()] = true;
    }
    return open;
}
} // namespace

IndexBox readLatticeBox(const Dictionary& dict, const Lattice& lattice)
{
    const Vector min = lattice.readPoint(dict, "min");
    const Vector max = lattice.readPoint(dict, "max");
    for (int axis = 0; axis < lattice.dimension(); ++axis)
    {
        if (!(max[axis] > min[axis]))
        {
            dict.error("max", std::string("expected max > min on every axis, found ") +
                                  axisName(axis) + ": max " + format("%.10g", max[axis]) +
                                  " <= min " + format("%.10g", min[axis]));
        }
    }
    return IndexBox{lattice.readIndex(dict, "min"), lattice.readIndex(dict, "max")};
}

BoxWall::BoxWall(const Dictionary& dict, const Lattice& lattice)
    : WallGeometry(dict), dimension_(lattice.dimension()), box_(readLatticeBox(dict, lattice)),
      solid_(dict.getWord("solid", {"outside", "inside"}) == "outside" ? Solid::outside
                                                                        : Solid::inside),
      open_(readOpenFaces(dict, lattice.dimension()))
{
}

IndexBox BoxWall::bounds() const
{
    IndexBox bounds = box_;
    if (solid_ == Solid::outside)
    {
        for (int axis = 0; axis < dimension_; ++axis)
        {
            bounds.lo[axis] -= open_[2 * axis] ? 0 : layers() - 1;
            bounds.hi[axis] += open_[2 * axis + 1] ? 0 : layers() - 1;
        }
    }
    return bounds;
}

int BoxWall::layerOf(const LatticeIndex& index) const
{
    return solid_ == Solid::outside ? tankLayer(index) : obstacleLayer(index);
}

int BoxWall::tankLayer(const LatticeIndex& index) const
{
    int layer = fluidSide;
    for (int axis = 0; axis < dimension_; ++axis)
    {
        const int outside[2] = {box_.lo[axis] - index[axis], index[axis] - box_.hi[axis]};
        for (int side = 0; side < 2; ++side)
        {
            if (!open_[2 * axis + side])
            {
                layer = std::max(layer, outside[side]);
            }
            else if (outside[side] > 0)
            {
                // Past the plane of an open face: neither wall nor inside the tank.
                return beyond;
            }
        }
    }
    return layer < 0 ? fluidSide : layer;
}

int BoxWall::obstacleLayer(const LatticeIndex& index) const
{
    if (!box_.contains(index))
    {
        return fluidSide;
    }
    int layer = beyond;
    for (int axis = 0; axis < dimension_; ++axis)
    {
        const int inside[2] = {index[axis] - box_.lo[axis], box_.hi[axis] - index[axis]};
        for (int side = 0; side < 2; ++side)
        {
            if (!open_[2 * axis + side])
            {
                layer = std::min(layer, inside[side]);
            }
        }
    }
    return layer;
}

BoxFluid::BoxFluid(const Dictionary& dict, const Lattice& lattice)
    : FluidRegion(dict), box_(readLatticeBox(dict, lattice))
{
}

void registerBoxGeometry(GeometryRegistry& registry)
{
    registry.addWall("box", [](const Dictionary& dict, const Lattice& lattice)
                     { return std::make_unique<BoxWall>(dict, lattice); });
    registry.addFluid("box", [](const Dictionary& dict, const Lattice& lattice)
                      { return std::make_unique<BoxFluid>(dict, lattice); });
}
} // namespace mps
