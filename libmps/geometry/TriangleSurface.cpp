// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/TriangleSurface.hpp"

#include "core/Log.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>

namespace mps
{
namespace
{
std::string pointText(const Vector& x)
{
    return format("(%.6g, %.6g, %.6g)", x[0], x[1], x[2]);
}
} // namespace

int TriangleSurface::vertexIndex(const Vector& x)
{
    const auto [it, isNew] = weld_.try_emplace(WeldKey{x[0], x[1], x[2]},
                                               static_cast<int>(vertices.size()));
    if (isNew)
    {
        vertices.push_back(x);
    }
    return it->second;
}

void TriangleSurface::addTriangle(const Vector& a, const Vector& b, const Vector& c)
{
    triangles.push_back({vertexIndex(a), vertexIndex(b), vertexIndex(c)});
}

Vector TriangleSurface::boundsMin() const
{
    Vector lo = vertices.empty() ? Vector::Zero() : vertices.front();
    for (const auto& x : vertices)
    {
        lo = lo.cwiseMin(x);
    }
    return lo;
}

Vector TriangleSurface::boundsMax() const
{
    Vector hi = vertices.empty() ? Vector::Zero() : vertices.front();
    for (const auto& x : vertices)
    {
        hi = hi.cwiseMax(x);
    }
    return hi;
}

void TriangleSurface::removeDegenerate()
{
    std::erase_if(triangles, [&](const std::array<int, 3>& t)
    {
        const Vector& a = vertices[t[0]];
        return (vertices[t[1]] - a).cross(vertices[t[2]] - a).squaredNorm() == 0;
    });
}

std::string TriangleSurface::closednessProblem() const
{
    std::map<std::pair<int, int>, int> edgeUse;
    for (const auto& t : triangles)
    {
        for (int k = 0; k < 3; ++k)
        {
            const int a = t[k], b = t[(k + 1) % 3];
            ++edgeUse[{std::min(a, b), std::max(a, b)}];
        }
    }
    std::size_t boundary = 0, nonManifold = 0;
    std::vector<std::string> where;
    for (const auto& [edge, use] : edgeUse)
    {
        if (use == 2)
        {
            continue;
        }
        use == 1 ? ++boundary : ++nonManifold;
        if (where.size() < 3)
        {
            where.push_back(pointText(0.5 * (vertices[edge.first] + vertices[edge.second])));
        }
    }
    if (triangles.empty())
    {
        return "it holds no triangles";
    }
    if (boundary == 0 && nonManifold == 0)
    {
        return "";
    }
    std::string text = std::to_string(boundary) + " boundary edges (edges of only one triangle)"
                       " and " + std::to_string(nonManifold) +
                       " non-manifold edges (edges of three or more), e.g. at";
    for (std::size_t k = 0; k < where.size(); ++k)
    {
        text += (k ? ", " : " ") + where[k];
    }
    return text;
}
} // namespace mps
