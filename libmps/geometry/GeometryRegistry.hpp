// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The wall and fluid region types of mpsParticleGen by name (the `type` key of each entry of
//  `walls` and `fluid`). Types are added by one explicit register function per family, called
//  from standard(), rather than by static-initialisation macros that a linker may drop from a
//  static library. An unknown name is an error that lists the valid ones.
//
//  Example (adding a type)
//      void registerStlGeometry(GeometryRegistry& registry)
//      {
//          registry.addWall("stl", [](const Dictionary& dict, const Lattice& lattice)
//                           { return std::make_unique<StlWall>(dict, lattice); });
//      }
#include "geometry/FluidRegion.hpp"
#include "geometry/WallGeometry.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace mps
{
class GeometryRegistry
{
public:
    using WallFactory =
        std::function<std::unique_ptr<WallGeometry>(const Dictionary&, const Lattice&)>;
    using FluidFactory =
        std::function<std::unique_ptr<FluidRegion>(const Dictionary&, const Lattice&)>;

    //- Every geometry type libmps provides.
    static const GeometryRegistry& standard();

    void addWall(const std::string& type, WallFactory factory);
    void addFluid(const std::string& type, FluidFactory factory);

    //- The wall that dict describes, by its `type` key.
    std::unique_ptr<WallGeometry> newWall(const Dictionary& dict, const Lattice& lattice) const;
    std::unique_ptr<FluidRegion> newFluid(const Dictionary& dict, const Lattice& lattice) const;

    std::vector<std::string> wallTypes() const;
    std::vector<std::string> fluidTypes() const;

private:
    std::map<std::string, WallFactory> walls_;
    std::map<std::string, FluidFactory> fluid_;
};
} // namespace mps
