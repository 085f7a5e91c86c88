// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A wall of mpsParticleGen: a solid whose lattice points near its surface become wall and dummy
//  particles. A wall type only answers, for one lattice point, how many lattice layers deep into
//  the solid it is; the generator turns layer 0 into `wall` particles (they take part in the
//  pressure Poisson equation), layers 1..layers-1 into `dummy` particles (they complete the
//  number density) and keeps fluid off the rest. That one question is all a new wall type (gmsh,
//  STL) has to answer, so it is added beside `box` without touching the generator.
//
//  Keys read here, common to every wall type (the rest belong to the type):
//      walls:
//        - name: tank      # used in the report
//          type: box       # GeometryRegistry name
//          layers: 3       # optional, default 3: one wall layer and two dummy layers
#include "geometry/Lattice.hpp"

#include <limits>
#include <optional>
#include <string>

namespace mps
{
class Dictionary;

class WallGeometry
{
public:
    //- A layerOf result for a point on the fluid side (inside a tank, outside an obstacle).
    static constexpr int fluidSide = -1;
    //- A layerOf result for a point no fluid may take and no particle is put on (past an open
    //  face of a tank, far inside a solid).
    static constexpr int beyond = std::numeric_limits<int>::max();

    //- Reads name and layers (default 3, the paper's one wall plus two dummy layers).
    explicit WallGeometry(const Dictionary& dict);
    virtual ~WallGeometry() = default;

    const std::string& name() const { return name_; }
    int layers() const { return layers_; }

    //- A lattice box that holds every point of layer 0..layers-1; the generator visits it.
    virtual IndexBox bounds() const = 0;

    //- Lattice layer of index in the solid: 0 on the wall surface, 1, 2, ... deeper in. A
    //  negative value is the fluid side; a value >= layers() a point inside the solid that is
    //  no particle (beyond the particle layers) and keeps fluid out.
    virtual int layerOf(const LatticeIndex& index) const = 0;

    //- For a lattice point on the fluid side that lies closer to the wall's surface than the
    //  fluid may come (a surface wall's clearance): the point on the surface where the wall
    //  puts a wall particle in its place. layerOf gives such a point layer 0; the generator
    //  drops it from the fluid, counts it, and puts the wall particle here. Empty for every
    //  other point, and always for walls whose surfaces lie on lattice planes (box).
    virtual std::optional<Vector> surfaceParticle(const LatticeIndex& index) const
    {
        (void)index;
        return std::nullopt;
    }

private:
    std::string name_;
    int layers_;
};
} // namespace mps
