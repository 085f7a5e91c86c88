// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A triangulated surface as mpsParticleGen uses it: welded vertices (one index per distinct
//  point, so that two triangles sharing an edge share its two vertex indices) and triangles.
//  Where it comes from (gmsh: .geo, .msh, .stl, .step, .brep) is readGmshSurface's concern;
//  this class only answers questions of topology: is it closed, and if not, where not.
//
//  A surface is closed when every edge belongs to exactly two triangles. An edge of one
//  triangle is a boundary edge (a hole or an open side); an edge of three or more is
//  non-manifold. Either way inside and outside are not defined, so a wall refuses it, naming
//  how many such edges there are and where the first few lie.
#include "core/Types.hpp"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace mps
{
struct TriangleSurface
{
    std::vector<Vector> vertices;
    std::vector<std::array<int, 3>> triangles;

    //- Adds a triangle by its corner points, welding corners that are bitwise equal to an
    //  earlier vertex (gmsh and STL writers repeat a shared corner exactly).
    void addTriangle(const Vector& a, const Vector& b, const Vector& c);

    //- Corner k of triangle t.
    const Vector& corner(std::size_t t, int k) const { return vertices[triangles[t][k]]; }

    Vector boundsMin() const;
    Vector boundsMax() const;

    //- Drops triangles of zero area (two welded corners the same, or collinear corners).
    void removeDegenerate();

    //- Empty when closed; otherwise a sentence such as "12 boundary edges (edges of only one
    //  triangle), e.g. near (0.1, 0, 0.2), (0.1, 0, 0.21); 0 non-manifold edges".
    std::string closednessProblem() const;

    //- Internal: the vertex index of x, welded to an existing one when bitwise equal.
    int vertexIndex(const Vector& x);

private:
    struct WeldKey
    {
        double x, y, z;
        bool operator<(const WeldKey& o) const
        {
            return x != o.x ? x < o.x : (y != o.y ? y < o.y : z < o.z);
        }
    };
    std::map<WeldKey, int> weld_;
};
} // namespace mps
