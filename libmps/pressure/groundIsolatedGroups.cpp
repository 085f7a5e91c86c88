// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/groundIsolatedGroups.hpp"

#include <algorithm>
#include <numeric>

namespace mps
{
namespace
{
std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t i)
{
    while (parent[i] != i)
    {
        parent[i] = parent[parent[i]]; // path halving
        i = parent[i];
    }
    return i;
}
} // namespace

std::size_t groundIsolatedGroups(const Particles& particles, const NeighbourList& neighbours,
                                 Scalar reLaplacian, std::vector<char>& isUnknown)
{
    const std::size_t n = particles.size();
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    std::vector<char> grounded(n, 0);
    const auto takesPart = [&](const Neighbour& nb)
    { return nb.r < reLaplacian && particles.type[nb.j] != ParticleType::dummy; };

    for (std::size_t i = 0; i < n; ++i)
    {
        if (!isUnknown[i])
        {
            continue;
        }
        for (const Neighbour& nb : neighbours[i])
        {
            if (!takesPart(nb))
            {
                continue;
            }
            if (!isUnknown[nb.j])
            {
                grounded[i] = 1; // a Dirichlet neighbour
                continue;
            }
            const auto a = findRoot(parent, static_cast<std::uint32_t>(i));
            const auto b = findRoot(parent, nb.j);
            if (a != b)
            {
                parent[std::max(a, b)] = std::min(a, b);
            }
        }
    }
    // A group is grounded when any member is; find each ungrounded group's loosest particle.
    std::vector<char> rootGrounded(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (isUnknown[i] && grounded[i])
        {
            rootGrounded[findRoot(parent, static_cast<std::uint32_t>(i))] = 1;
        }
    }
    std::vector<std::int64_t> loosest(n, -1);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!isUnknown[i])
        {
            continue;
        }
        const auto root = findRoot(parent, static_cast<std::uint32_t>(i));
        if (!rootGrounded[root] &&
            (loosest[root] < 0 ||
             particles.numberDensity[i] < particles.numberDensity[loosest[root]]))
        {
            loosest[root] = static_cast<std::int64_t>(i);
        }
    }
    std::size_t groups = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (loosest[i] >= 0)
        {
            isUnknown[loosest[i]] = 0;
            ++groups;
        }
    }
    return groups;
}
} // namespace mps
