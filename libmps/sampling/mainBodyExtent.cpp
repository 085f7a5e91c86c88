// SPDX-License-Identifier: GPL-3.0-or-later
#include "sampling/mainBodyExtent.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mps
{
double mainBodyExtent(const Particles& particles, const Vector& origin, const Vector& direction,
                      double l0, int maxGap, const std::function<bool(const Vector&)>& select)
{
    const Vector d = direction.normalized();
    std::vector<double> binMax; // largest s in each bin, or -1 when empty
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!particles.isFluid(i) || !select(particles.position[i]))
        {
            continue;
        }
        const double s = (particles.position[i] - origin).dot(d);
        if (s < 0 || !std::isfinite(s))
        {
            continue;
        }
        const auto bin = static_cast<std::size_t>(s / l0);
        if (bin > 1000000)
        {
            continue; // far away: not the main body anyway
        }
        if (bin >= binMax.size())
        {
            binMax.resize(bin + 1, -1.0);
        }
        binMax[bin] = std::max(binMax[bin], s);
    }
    double extent = 0;
    int gap = 0;
    for (const double s : binMax)
    {
        if (s < 0)
        {
            if (++gap > maxGap)
            {
                break;
            }
            continue;
        }
        gap = 0;
        extent = s;
    }
    return extent;
}
} // namespace mps
