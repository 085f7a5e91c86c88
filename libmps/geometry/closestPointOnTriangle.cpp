// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/closestPointOnTriangle.hpp"

#include <Eigen/Geometry>

#include <algorithm>

namespace mps
{
Vector closestPointOnSegment(const Vector& p, const Vector& a, const Vector& b)
{
    const Vector d = b - a;
    const Scalar length2 = d.squaredNorm();
    if (length2 == 0)
    {
        return a;
    }
    return a + std::clamp(d.dot(p - a) / length2, Scalar(0), Scalar(1)) * d;
}

Vector closestPointOnTriangle(const Vector& p, const Vector& a, const Vector& b, const Vector& c)
{
    const Vector n = (b - a).cross(c - a);
    const Scalar n2 = n.squaredNorm();
    if (n2 > 0)
    {
        const Vector foot = p - n * (n.dot(p - a) / n2);
        // The foot is inside when it lies on the inner side of all three edges.
        const bool inside = n.dot((b - a).cross(foot - a)) >= 0 &&
                            n.dot((c - b).cross(foot - b)) >= 0 &&
                            n.dot((a - c).cross(foot - c)) >= 0;
        if (inside)
        {
            return foot;
        }
    }
    Vector best = closestPointOnSegment(p, a, b);
    for (const Vector& q : {closestPointOnSegment(p, b, c), closestPointOnSegment(p, c, a)})
    {
        if ((q - p).squaredNorm() < (best - p).squaredNorm())
        {
            best = q;
        }
    }
    return best;
}
} // namespace mps
