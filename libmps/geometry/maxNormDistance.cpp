// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/maxNormDistance.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mps
{
Scalar maxNormPlaneDistance(const Vector& p, const Vector& a, const Vector& normal)
{
    const Scalar l1 = normal.cwiseAbs().sum();
    return l1 > 0 ? std::abs(normal.dot(p - a)) / l1 : std::numeric_limits<Scalar>::infinity();
}

Scalar maxNormSegmentDistance(const Vector& p, const Vector& a, const Vector& b)
{
    //- f(s) = max_i |c_i - s d_i| is convex and piecewise linear in s, so its minimum over
    //  [0, 1] is at an end or at a kink: where one term is zero or two terms are equal.
    const Vector c = p - a, d = b - a;
    const auto f = [&](Scalar s) { return (c - s * d).cwiseAbs().maxCoeff(); };
    Scalar best = std::min(f(0), f(1));
    const auto tryAt = [&](Scalar s)
    {
        if (s > 0 && s < 1)
        {
            best = std::min(best, f(s));
        }
    };
    for (int i = 0; i < 3; ++i)
    {
        if (d[i] != 0)
        {
            tryAt(c[i] / d[i]);
        }
        for (int j = i + 1; j < 3; ++j)
        {
            if (d[i] != d[j])
            {
                tryAt((c[i] - c[j]) / (d[i] - d[j]));
            }
            if (d[i] != -d[j])
            {
                tryAt((c[i] + c[j]) / (d[i] + d[j]));
            }
        }
    }
    return best;
}

Scalar maxNormDistance(const Vector& p, const Vector& a, const Vector& b, const Vector& c)
{
    const Vector n = (b - a).cross(c - a);
    const Scalar l1 = n.cwiseAbs().sum();
    if (l1 > 0)
    {
        //- The cube around p first touches the plane at a corner, p - t sign(n.(p-a)) sign(n);
        //  when that point lies in the triangle the plane distance is the answer. Otherwise
        //  (or when n has zero components and the touching set is wider) the minimum over the
        //  triangle is on its boundary, which the edges below find.
        const Scalar s = n.dot(p - a);
        const Scalar t = std::abs(s) / l1;
        const Vector q = p - (s < 0 ? -t : t) * n.cwiseSign();
        const Scalar area2 = n.squaredNorm();
        const Scalar u = (c - b).cross(q - b).dot(n) / area2;
        const Scalar v = (a - c).cross(q - c).dot(n) / area2;
        const Scalar w = 1 - u - v;
        if (u >= 0 && v >= 0 && w >= 0)
        {
            return t;
        }
    }
    return std::min({maxNormSegmentDistance(p, a, b), maxNormSegmentDistance(p, b, c),
                     maxNormSegmentDistance(p, c, a)});
}
} // namespace mps
