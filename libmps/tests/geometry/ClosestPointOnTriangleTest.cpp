// SPDX-License-Identifier: GPL-3.0-or-later
// The nearest point of a triangle: on the face, on an edge, at a corner, and against a dense
// sampling of random triangles.
#include "geometry/closestPointOnTriangle.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace mps::test
{
TEST(ClosestPointOnTriangle, faceEdgeAndCorner)
{
    const Vector a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_LT((closestPointOnTriangle(Vector(0.2, 0.3, 0.7), a, b, c) - Vector(0.2, 0.3, 0))
                  .norm(), 1e-15);
    EXPECT_LT((closestPointOnTriangle(Vector(0.5, -2, 1), a, b, c) - Vector(0.5, 0, 0)).norm(),
              1e-15);
    EXPECT_LT((closestPointOnTriangle(Vector(1, 1, -1), a, b, c) - Vector(0.5, 0.5, 0)).norm(),
              1e-15);
    EXPECT_LT((closestPointOnTriangle(Vector(-1, -1, 3), a, b, c) - a).norm(), 1e-15);
    EXPECT_LT((closestPointOnTriangle(Vector(3, -0.5, 0), a, b, c) - b).norm(), 1e-15);
}

TEST(ClosestPointOnTriangle, noSampledPointOfTheTriangleIsNearer)
{
    std::mt19937 random(7);
    std::uniform_real_distribution<Scalar> u(-1, 1);
    const auto point = [&] { return Vector(u(random), u(random), u(random)); };
    const int samples = 60;
    for (int trial = 0; trial < 200; ++trial)
    {
        const Vector a = point(), b = point(), c = point(), p = 2 * point();
        const Vector q = closestPointOnTriangle(p, a, b, c);
        const Scalar d = (q - p).norm();
        // q lies in the triangle's plane, and no sampled point of the triangle is nearer.
        const Vector n = (b - a).cross(c - a);
        EXPECT_NEAR(n.dot(q - a), 0, 1e-12 * n.norm());
        Scalar nearest = (a - p).norm();
        for (int i = 0; i <= samples; ++i)
        {
            for (int j = 0; i + j <= samples; ++j)
            {
                const Vector s = a + (b - a) * i / samples + (c - a) * j / samples;
                nearest = std::min(nearest, (s - p).norm());
            }
        }
        // The sampling is within (edge / samples) of every triangle point.
        const Scalar spacing = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}) / samples;
        EXPECT_LE(d, nearest + 1e-12);
        EXPECT_GE(d, nearest - spacing);
    }
}
} // namespace mps::test
