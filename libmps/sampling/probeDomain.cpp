// SPDX-License-Identifier: GPL-3.0-or-later
#include "sampling/probeDomain.hpp"

#include "core/Log.hpp"

#include <cmath>

namespace mps
{
namespace
{
//- Round-off allowance, so that a point written on a wall face with the spacing's digits counts.
double slack(const ProbeDomain& domain, int d)
{
    const double size = domain.high[d] - domain.low[d];
    return std::isfinite(size) ? 1e-9 * std::max(size, 1.0) : 0.0;
}
} // namespace

bool ProbeDomain::contains(const Vector& x) const
{
    for (int d = 0; d < dimension; ++d)
    {
        if (!(x[d] >= low[d] - slack(*this, d) && x[d] <= high[d] + slack(*this, d)))
        {
            return false;
        }
    }
    return true;
}

std::string ProbeDomain::describe() const
{
    static const char* axes[] = {"x", "y", "z"};
    std::string text;
    for (int d = 0; d < dimension; ++d)
    {
        text += format("%s%s [%g, %g]", d > 0 ? ", " : "", axes[d], low[d], high[d]);
    }
    return text + " m";
}

ProbeDomain probeDomainOf(const Particles& particles)
{
    ProbeDomain domain;
    domain.dimension = particles.dimension;
    const ParticleBox box = wallBoundingBox(particles);
    if (!box.empty())
    {
        domain.low = box.low;
        domain.high = box.high;
    }
    return domain;
}

Vector readProbePoint(const Dictionary& dict, const std::string& key, const ProbeDomain& domain)
{
    const Vector x = dict.get<Vector>(key);
    if (!domain.contains(x))
    {
        dict.error(key, format("the point (%g %g %g) is outside the domain, the walls' bounding "
                               "box %s; a probe must lie inside it (check the units: m)",
                               x[0], x[1], x[2], domain.describe().c_str()));
    }
    return x;
}
} // namespace mps
