// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/GeometryRegistry.hpp"

#include "dictionary/Dictionary.hpp"
#include "geometry/BoxGeometry.hpp"
#include "geometry/SurfaceGeometry.hpp"

namespace mps
{
namespace
{
template<class Factory>
std::vector<std::string> names(const std::map<std::string, Factory>& factories)
{
    std::vector<std::string> list;
    for (const auto& entry : factories)
    {
        list.push_back(entry.first);
    }
    return list;
}
} // namespace

const GeometryRegistry& GeometryRegistry::standard()
{
    static const GeometryRegistry registry = []
    {
        GeometryRegistry r;
        registerBoxGeometry(r);
        registerSurfaceGeometry(r);
        return r;
    }();
    return registry;
}

void GeometryRegistry::addWall(const std::string& type, WallFactory factory)
{
    walls_[type] = std::move(factory);
}

void GeometryRegistry::addFluid(const std::string& type, FluidFactory factory)
{
    fluid_[type] = std::move(factory);
}

std::unique_ptr<WallGeometry> GeometryRegistry::newWall(const Dictionary& dict,
                                                        const Lattice& lattice) const
{
    return walls_.at(dict.getWord("type", wallTypes()))(dict, lattice);
}

std::unique_ptr<FluidRegion> GeometryRegistry::newFluid(const Dictionary& dict,
                                                        const Lattice& lattice) const
{
    return fluid_.at(dict.getWord("type", fluidTypes()))(dict, lattice);
}

std::vector<std::string> GeometryRegistry::wallTypes() const { return names(walls_); }
std::vector<std::string> GeometryRegistry::fluidTypes() const { return names(fluid_); }
} // namespace mps
