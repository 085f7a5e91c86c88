// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A closed triangulated surface sampled on a box of the particle lattice: for every lattice
//  point of the box, whether it is inside the surface, and its max-norm distance to a chosen
//  part of the surface.
//
//  Inside: ray parity along x, one ray per lattice line (j, k), all crossings of a line found
//  at once and sorted, so a box of N lines costs N plus the triangle-line pairs. The rays are
//  moved off the lattice lines by (1e-7 sqrt 2, 1e-7 sqrt 3) l0, so that they do not run along
//  the faces and edges of lattice-aligned geometry; a ray that still meets a shared edge
//  exactly is counted by one of its two triangles only (the one on the positive side of the
//  edge, evaluated with the same canonical vertex order in both), so parity stays right on a
//  welded closed surface. Points within that offset of the surface may come out on either
//  side; the walls decide those by their distance instead.
#include "geometry/Lattice.hpp"
#include "geometry/TriangleSurface.hpp"

#include <vector>

namespace mps
{
class SurfaceLattice
{
public:
    SurfaceLattice(const TriangleSurface& surface, const Lattice& lattice, const IndexBox& box);

    const IndexBox& box() const { return box_; }
    bool contains(const LatticeIndex& index) const { return box_.contains(index); }
    //- Position of index in the arrays below (index must be in the box).
    std::size_t offset(const LatticeIndex& index) const;

    //- 1 where the lattice point is inside the surface.
    std::vector<char> inside() const;

    //- Max-norm distance of every point to the triangles t with use[t] != 0, exact up to
    //  limit and +infinity beyond.
    std::vector<Scalar> distance(const std::vector<char>& use, Scalar limit) const;

    //- For each lattice point of at (in the box), the nearest point (Euclidean) of the
    //  triangles t with use[t] != 0, searched within limit of the point; a point with no
    //  triangle within limit keeps its own position.
    std::vector<Vector> nearestPoints(const std::vector<char>& use,
                                      const std::vector<LatticeIndex>& at, Scalar limit) const;

private:
    const TriangleSurface& surface_;
    const Lattice& lattice_;
    IndexBox box_;
    LatticeIndex size_{};
};
} // namespace mps
