// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulation/Domain.hpp"

#include "boundary/openTop.hpp"
#include "core/Log.hpp"
#include "core/Parallel.hpp"

#include <algorithm>
#include <cmath>

namespace mps
{
namespace
{
constexpr double unbounded = 1e300;
}

std::string Domain::describe() const
{
    const auto bound = [](double v) { return std::abs(v) >= unbounded ? std::string("open")
                                                                      : format("%g", v); };
    std::string text = "x [" + bound(low[0]) + ", " + bound(high[0]) + "], y [" + bound(low[1]) +
                       ", " + bound(high[1]) + "], z [" + bound(low[2]) + ", " + bound(high[2]) +
                       "] m";
    return text;
}

Domain domainOf(const Particles& particles, const Vector& g, double l0)
{
    Domain domain;
    domain.reach = openTopReach * l0;
    if (g.norm() > 0)
    {
        domain.up = -g / g.norm();
    }
    const ParticleBox box = wallBoundingBox(particles);
    if (box.empty())
    {
        return domain;
    }
    const Vector low = box.low, high = box.high;
    if (g.norm() > 0)
    {
        domain.wallHeight = (high - low).cwiseAbs().dot(g.cwiseAbs()) / g.norm();
    }
    for (int d = 0; d < particles.dimension; ++d)
    {
        domain.low[d] = g[d] > 0 ? -unbounded : low[d];
        domain.high[d] = g[d] < 0 ? unbounded : high[d];
    }
    return domain;
}

namespace
{
//- No wall or dummy particle within reach above x: x has left over the walls' top
//  (boundary/openTop.hpp). Looks at every particle, but only for the few that leave in a step.
bool overTop(const Particles& particles, const Domain& domain, const Vector& x)
{
    if (domain.up.isZero())
    {
        return false;
    }
    for (std::size_t j = 0; j < particles.size(); ++j)
    {
        const Vector d = particles.position[j] - x;
        if (!particles.isFluid(j) && boundaryAbove(d, domain.up, domain.reach))
        {
            return false;
        }
    }
    return true;
}
} // namespace

RemovedFluid removeParticlesOutside(Particles& particles, const Domain& domain)
{
    // Almost every step removes nothing: a parallel test first, so that the 0.6 MB list of kept
    // particles is built (and its pages faulted in, then unmapped) only when one has left.
    const auto outside = [&](std::size_t i)
    { return particles.isFluid(i) && !domain.contains(particles.position[i]); };
    if (parallelMax(particles.size(), [&](std::size_t i) { return outside(i) ? 1.0 : 0.0; }) == 0)
    {
        return {};
    }
    RemovedFluid result;
    std::vector<std::size_t> keep;
    keep.reserve(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!outside(i))
        {
            keep.push_back(i);
            continue;
        }
        ++result.removed;
        result.overTop += overTop(particles, domain, particles.position[i]);
    }
    if (result.removed > 0)
    {
        particles.permute(keep); // a selection: keep is increasing, so order is preserved
    }
    return result;
}
} // namespace mps
