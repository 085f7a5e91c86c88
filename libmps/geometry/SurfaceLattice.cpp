// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/SurfaceLattice.hpp"

#include "geometry/closestPointOnTriangle.hpp"
#include "geometry/maxNormDistance.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace mps
{
namespace
{
//- The lattice box of the points within limit (per axis) of triangle a, b, c, clipped to box.
IndexBox boxNear(const Vector& a, const Vector& b, const Vector& c, Scalar limit,
                 const Lattice& lattice, const IndexBox& box)
{
    IndexBox near;
    for (int axis = 0; axis < 3; ++axis)
    {
        const Scalar origin = lattice.origin()[axis], l0 = lattice.spacing();
        const Scalar mn = std::min({a[axis], b[axis], c[axis]}) - limit - origin;
        const Scalar mx = std::max({a[axis], b[axis], c[axis]}) + limit - origin;
        near.lo[axis] = std::max(box.lo[axis], static_cast<int>(std::ceil(mn / l0)));
        near.hi[axis] = std::min(box.hi[axis], static_cast<int>(std::floor(mx / l0)));
    }
    return near;
}

//- Offset of the rays from the lattice lines in y and z, in l0: irrational ratios, far below
//  any distance the walls resolve (0.01 l0).
const Scalar rayOffsetY = 1e-7 * std::sqrt(2.0);
const Scalar rayOffsetZ = 1e-7 * std::sqrt(3.0);

//- Which side of the edge u->v (u < v by vertex index, so both triangles of a shared edge
//  compute the same number) the point (y, z) lies in projection onto the y-z plane.
Scalar edgeSide(const Vector& u, const Vector& v, Scalar y, Scalar z)
{
    return (v[1] - u[1]) * (z - u[2]) - (v[2] - u[2]) * (y - u[1]);
}

//- Does the x-ray at (y, z) cross triangle t? Tie rule on an edge: the triangle on the
//  positive side of the canonical edge takes the crossing.
bool crosses(const TriangleSurface& s, std::size_t t, Scalar y, Scalar z)
{
    for (int k = 0; k < 3; ++k)
    {
        int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
        const int w = s.triangles[t][(k + 2) % 3];
        if (b < a)
        {
            std::swap(a, b);
        }
        const Scalar side = edgeSide(s.vertices[a], s.vertices[b], y, z);
        const Scalar third = edgeSide(s.vertices[a], s.vertices[b], s.vertices[w][1],
                                      s.vertices[w][2]);
        if (!(side * third > 0 || (side == 0 && third > 0)))
        {
            return false;
        }
    }
    return true;
}
} // namespace

SurfaceLattice::SurfaceLattice(const TriangleSurface& surface, const Lattice& lattice,
                               const IndexBox& box)
    : surface_(surface), lattice_(lattice), box_(box)
{
    for (int axis = 0; axis < 3; ++axis)
    {
        size_[axis] = std::max(0, box_.hi[axis] - box_.lo[axis] + 1);
    }
}

std::size_t SurfaceLattice::offset(const LatticeIndex& index) const
{
    return (static_cast<std::size_t>(index[2] - box_.lo[2]) * size_[1] +
            (index[1] - box_.lo[1])) * size_[0] + (index[0] - box_.lo[0]);
}

std::vector<char> SurfaceLattice::inside() const
{
    const Scalar l0 = lattice_.spacing();
    const Vector& origin = lattice_.origin();
    const std::size_t lines = static_cast<std::size_t>(size_[1]) * size_[2];
    // (line, x) of every crossing, sorted to walk each line once.
    std::vector<std::pair<std::size_t, Scalar>> hits;
    for (std::size_t t = 0; t < surface_.triangles.size(); ++t)
    {
        const Vector& a = surface_.corner(t, 0);
        const Vector& b = surface_.corner(t, 1);
        const Vector& c = surface_.corner(t, 2);
        const Vector n = (b - a).cross(c - a);
        if (n[0] == 0)
        {
            continue; // parallel to the rays: its neighbours carry the crossings
        }
        int lo[3], hi[3];
        for (int axis = 1; axis < 3; ++axis)
        {
            const Scalar offset = axis == 1 ? rayOffsetY : rayOffsetZ;
            const Scalar mn = std::min({a[axis], b[axis], c[axis]});
            const Scalar mx = std::max({a[axis], b[axis], c[axis]});
            lo[axis] = std::max(box_.lo[axis],
                                static_cast<int>(std::ceil((mn - origin[axis]) / l0 - offset)));
            hi[axis] = std::min(box_.hi[axis],
                                static_cast<int>(std::floor((mx - origin[axis]) / l0 - offset)));
        }
        for (int k = lo[2]; k <= hi[2]; ++k)
        {
            const Scalar z = origin[2] + l0 * (k + rayOffsetZ);
            for (int j = lo[1]; j <= hi[1]; ++j)
            {
                const Scalar y = origin[1] + l0 * (j + rayOffsetY);
                if (crosses(surface_, t, y, z))
                {
                    const Scalar x = a[0] - (n[1] * (y - a[1]) + n[2] * (z - a[2])) / n[0];
                    hits.emplace_back(static_cast<std::size_t>(k - box_.lo[2]) * size_[1] +
                                          (j - box_.lo[1]),
                                      x);
                }
            }
        }
    }
    std::sort(hits.begin(), hits.end());

    std::vector<char> in(lines * size_[0], 0);
    std::size_t h = 0;
    for (std::size_t line = 0; line < lines; ++line)
    {
        std::size_t first = h;
        while (h < hits.size() && hits[h].first == line)
        {
            ++h;
        }
        std::size_t crossed = first;
        for (int i = 0; i < size_[0]; ++i)
        {
            const Scalar x = origin[0] + l0 * (box_.lo[0] + i);
            while (crossed < h && hits[crossed].second < x)
            {
                ++crossed;
            }
            in[line * size_[0] + i] = static_cast<char>((crossed - first) % 2);
        }
    }
    return in;
}

std::vector<Scalar> SurfaceLattice::distance(const std::vector<char>& use, Scalar limit) const
{
    std::vector<Scalar> d(static_cast<std::size_t>(size_[0]) * size_[1] * size_[2],
                          std::numeric_limits<Scalar>::infinity());
    for (std::size_t t = 0; t < surface_.triangles.size(); ++t)
    {
        if (!use[t])
        {
            continue;
        }
        const Vector& a = surface_.corner(t, 0);
        const Vector& b = surface_.corner(t, 1);
        const Vector& c = surface_.corner(t, 2);
        const Vector n = (b - a).cross(c - a);
        const IndexBox near = boxNear(a, b, c, limit, lattice_, box_);
        Lattice::forEach(near, [&](const LatticeIndex& index)
        {
            const Vector p = lattice_.point(index);
            Scalar& best = d[offset(index)];
            if (maxNormPlaneDistance(p, a, n) < std::min(best, limit))
            {
                const Scalar dist = maxNormDistance(p, a, b, c);
                if (dist < best && dist <= limit)
                {
                    best = dist;
                }
            }
        });
    }
    return d;
}

std::vector<Vector> SurfaceLattice::nearestPoints(const std::vector<char>& use,
                                                  const std::vector<LatticeIndex>& at,
                                                  Scalar limit) const
{
    std::unordered_map<std::size_t, std::size_t> slot;
    std::vector<Vector> nearest;
    std::vector<Scalar> best(at.size(), std::numeric_limits<Scalar>::infinity());
    for (const LatticeIndex& index : at)
    {
        slot.emplace(offset(index), nearest.size());
        nearest.push_back(lattice_.point(index));
    }
    const std::vector<Vector> points = nearest;
    for (std::size_t t = 0; t < surface_.triangles.size() && !slot.empty(); ++t)
    {
        if (!use[t])
        {
            continue;
        }
        const Vector& a = surface_.corner(t, 0);
        const Vector& b = surface_.corner(t, 1);
        const Vector& c = surface_.corner(t, 2);
        Lattice::forEach(boxNear(a, b, c, limit, lattice_, box_), [&](const LatticeIndex& index)
        {
            const auto it = slot.find(offset(index));
            if (it == slot.end())
            {
                return;
            }
            const std::size_t s = it->second;
            const Vector q = closestPointOnTriangle(points[s], a, b, c);
            const Scalar d = (q - points[s]).norm();
            if (d < best[s] && d <= limit)
            {
                best[s] = d;
                nearest[s] = q;
            }
        });
    }
    return nearest;
}
} // namespace mps
