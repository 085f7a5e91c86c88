// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A region of mpsParticleGen filled with fluid particles: the lattice points it contains that
//  no wall takes as a particle and that every wall leaves on its fluid side. A fluid region type
//  only answers whether it contains a lattice point, so a gmsh or STL region is added beside
//  `box` without touching the generator.
//
//  Keys read here, common to every fluid region type:
//      fluid:
//        - name: column    # used in the report and in errors
//          type: box       # GeometryRegistry name
#include "geometry/Lattice.hpp"

#include <string>
#include <vector>

namespace mps
{
class Dictionary;
class WallGeometry;

class FluidRegion
{
public:
    //- Reads name.
    explicit FluidRegion(const Dictionary& dict);
    virtual ~FluidRegion() = default;

    const std::string& name() const { return name_; }

    //- A lattice box that holds every point of the region; the generator visits it.
    virtual IndexBox bounds() const = 0;
    virtual bool contains(const LatticeIndex& index) const = 0;

    //- Called once every wall is read, before bounds() and contains(): a region bounded by
    //  the walls (a fill from a seed point) finds its points here. Others ignore the walls.
    virtual void bindWalls(const std::vector<const WallGeometry*>& walls) { (void)walls; }

private:
    std::string name_;
};
} // namespace mps
