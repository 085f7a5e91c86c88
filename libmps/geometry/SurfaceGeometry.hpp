// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Walls and fluid regions of mpsParticleGen from a geometry file, type `surface`: any file
//  gmsh reads (.stl, .msh, .geo, .step/.stp, .brep), its path relative to the case folder. The
//  surface must be closed (every edge shared by two triangles); an open one is an error that
//  says how many boundary edges it has and where. 3D cases only.
//
//  Wall layers. Let d be the max-norm distance (maxNormDistance.hpp) of a lattice point to the
//  surface, in l0. A point on the solid side (outside the surface for `solid: outside`, a
//  tank; inside for `solid: inside`, an obstacle) gets layer floor(d + 0.01): 0 is `wall`,
//  1..layers-1 `dummy`, deeper points are no particles but keep fluid out. A point with
//  d < 0.01 is on the surface: layer 0 whichever side the rays put it on. On the cubic lattice
//  d counts lattice planes, so a tank whose faces lie on lattice planes gives exactly the
//  particles of the `box` type, square edges and corners included; and as the Euclidean
//  distance is at least d, every solid-side point within `layers` l0 (Euclidean) of the surface
//  is a particle, which keeps the number density of the fluid next to the wall complete.
//
//  Fluid clearance. A fluid point must not stand closer than `clearance` l0 (max norm, default
//  0.02, at most 0.5) to the surface: a lattice point on the fluid side nearer than that is
//  dropped from the fluid (the report counts it, droppedNearWalls) and a wall particle is put
//  at its foot on the surface (the nearest surface point) instead (onSurface). Leaving a hole
//  would cost each fluid neighbour 7.6 % of n0 (a lattice neighbour at 1 l0 is w = 1.1 of
//  n0 = 14.42 at re = 2.1 l0). The particle on the surface moves at most sqrt(3) clearance l0
//  from its lattice point, toward the solid and so away from the fluid, and the fluid next to
//  it loses a little n: about 45 % of n0 per l0 of the move when a whole lattice plane moves.
//  Worst |n - n0| / n0 of the fluid (flat: the exact lattice sum for a face just inside the
//  clearance, as SurfaceGeometryTest checks; sphere: measured with SurfaceGeometryTest's
//  sphere, the 0.1 and 0.25 rows in a one-off run), and the wall particles within 1.5 l0 of
//  the sphere's surface, whose n rises as the surface particles move toward them:
//      clearance   flat face off the lattice   sphere of radius 10 l0   its wall particles
//      0.02        0.9 %                       0.5 %                    +0.6 %
//      0.1         4.4 % (2.3 % at 0.05 l0)    3.4 %                    +4.1 %
//      0.25        10.5 %                      8.3 %                    +12.5 %
//  The default, 0.02, is the largest clearance that keeps the fluid next to a flat wall within
//  1 % of n0 wherever the wall lies. A wall whose faces lie on lattice planes drops nothing
//  (the nearest fluid point is 1 l0 away) and its fluid has n = n0 exactly. Fluid points are
//  never inside the solid and never closer than `clearance` l0 to its surface, and every wall
//  particle lies in the solid or on its surface. `clearance: 0` drops nothing (a point within
//  0.01 l0 of the surface is on it, and a wall particle in its lattice place, at any
//  clearance).
//
//  Open faces. `open` lists faces of the surface's bounding box (xMin ... zMax, as for `box`):
//  the triangles lying in such a face carry no wall particles, lattice points in that face
//  count as inside the surface (for a tank: the fluid side, as the box's open face), and solid-
//  side points past its plane are outside the walls. So an open-top tank is drawn as a closed
//  box and listed with `open: [zMax]`.
//
//  The fluid type `surface` holds the lattice points inside a closed surface or on it (within
//  0.01 l0), as a box fluid holds the points on its faces.
//
//  Example
//      walls:
//        - name: tank
//          type: surface
//          file: constant/geometry/tank.geo
//          solid: outside          # outside (a tank) | inside (an obstacle)
//          open: [zMax]            # optional faces of the bounding box with no wall
//          layers: 3               # optional, default 3
//          clearance: 0.02         # optional, in l0 (max norm), from 0 to 0.5, default 0.02
//          meshSize: 0.0146        # optional, m: largest triangle edge when gmsh meshes
//                                  # a .geo/.step/.brep; default 2 l0
//        - name: cylinder
//          type: surface
//          file: constant/geometry/cylinder.stl
//          solid: inside
//      fluid:
//        - name: column
//          type: surface
//          file: constant/geometry/column.geo
#include "geometry/FluidRegion.hpp"
#include "geometry/SurfaceLattice.hpp"
#include "geometry/TriangleSurface.hpp"
#include "geometry/WallGeometry.hpp"

#include <array>
#include <filesystem>
#include <unordered_map>

namespace mps
{
class GeometryRegistry;

//- The closed surface of the `file` entry of dict: the path is taken relative to the case
//  folder (the parent of the dictionary's system/ folder). Missing files, unreadable files and
//  open surfaces, and files with no surface triangles (a .msh of volume elements only), are
//  InputErrors at `file`.
TriangleSurface readClosedSurface(const Dictionary& dict, const Lattice& lattice);

class SurfaceWall : public WallGeometry
{
public:
    SurfaceWall(const Dictionary& dict, const Lattice& lattice);

    IndexBox bounds() const override { return bounds_; }
    int layerOf(const LatticeIndex& index) const override;
    std::optional<Vector> surfaceParticle(const LatticeIndex& index) const override;

private:
    void classify(const Lattice& lattice);
    std::size_t offset(const LatticeIndex& index) const;

    TriangleSurface surface_;
    bool tank_;
    Scalar clearance_;
    std::array<bool, 6> open_{};
    IndexBox bounds_;
    IndexBox grid_;
    std::vector<int> layer_;
    //- Grid offset of each fluid-side point within the clearance -> its wall particle.
    std::unordered_map<std::size_t, Vector> surfaceParticle_;
};

class SurfaceFluid : public FluidRegion
{
public:
    SurfaceFluid(const Dictionary& dict, const Lattice& lattice);

    IndexBox bounds() const override { return grid_; }
    bool contains(const LatticeIndex& index) const override;

private:
    IndexBox grid_;
    std::vector<char> inside_;
};

//- Adds the wall type `surface` and the fluid types `surface` and `fill`.
void registerSurfaceGeometry(GeometryRegistry& registry);
} // namespace mps
