// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Boxes on the particle lattice, type `box` of mpsParticleGen: a wall box that is either a tank
//  (`solid: outside`, fluid inside, faces listed under `open` carry no wall) or an obstacle
//  (`solid: inside`), and a fluid box. Faces are snapped to lattice planes, so a box is a range
//  of lattice indices and every decision below is integer arithmetic.
//
//  Tank: a point's layer is the largest, over the closed faces, of its lattice distance outside
//  or on that face (xMin: imin - i, xMax: i - imax, ...); layers 0..layers-1 are particles, so
//  the walls fill the box grown by layers-1 on each closed face. The walls end at the plane of
//  an open face (inclusive); points past it are outside the tank. This is the paper's damBreak
//  construction: walls on the planes x = 0, x = 4L, y = 0, y = L, z = 0, two dummy layers
//  outside them, 56,295 boundary particles at l0 = L/20.
//  Obstacle: a point of the closed box has as layer its lattice distance to the nearest closed
//  face (a face resting on another solid is still a face); points deeper than layers-1 are no
//  particles but keep fluid out.
//
//  Example
//      walls:
//        - name: tank
//          type: box
//          min: [0, 0, 0]
//          max: [0.584, 0.146, 0.584]
//          solid: outside         # outside (a tank: fluid inside) | inside (an obstacle)
//          layers: 3              # optional, default 3
//          open: [zMax]           # optional: xMin xMax yMin yMax zMin zMax
//        - name: block
//          type: box
//          min: [0.292, 0.0584, 0]
//          max: [0.3139, 0.0876, 0.0438]
//          solid: inside
//      fluid:
//        - name: column
//          type: box
//          min: [0, 0, 0]
//          max: [0.146, 0.146, 0.292]
#include "geometry/FluidRegion.hpp"
#include "geometry/WallGeometry.hpp"

#include <array>

namespace mps
{
class GeometryRegistry;

//- The lattice box between the points min and max of dict, which must lie on lattice planes
//  with min < max on every axis.
IndexBox readLatticeBox(const Dictionary& dict, const Lattice& lattice);

class BoxWall : public WallGeometry
{
public:
    enum class Solid
    {
        outside,
        inside
    };

    BoxWall(const Dictionary& dict, const Lattice& lattice);

    IndexBox bounds() const override;
    int layerOf(const LatticeIndex& index) const override;

    Solid solid() const { return solid_; }
    //- Face 2*axis + side (side 0 the min face, 1 the max face) carries no wall.
    bool open(int face) const { return open_[face]; }

private:
    int tankLayer(const LatticeIndex& index) const;
    int obstacleLayer(const LatticeIndex& index) const;

    int dimension_;
    IndexBox box_;
    Solid solid_;
    std::array<bool, 6> open_{};
};

class BoxFluid : public FluidRegion
{
public:
    BoxFluid(const Dictionary& dict, const Lattice& lattice);

    IndexBox bounds() const override { return box_; }
    bool contains(const LatticeIndex& index) const override { return box_.contains(index); }

private:
    IndexBox box_;
};

//- Adds the wall type `box` and the fluid type `box`.
void registerBoxGeometry(GeometryRegistry& registry);
} // namespace mps
