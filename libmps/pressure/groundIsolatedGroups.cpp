// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/groundIsolatedGroups.hpp"

#include "core/Parallel.hpp"

#include <atomic>

namespace mps
{
namespace
{
//- Union-find over the unknowns, built in parallel with compare-and-swap links. A root is only
//  ever linked under a smaller root, so each group's root ends as its smallest particle index
//  whatever the order of the links: the groups, and all that follows, do not depend on the
//  thread count.
class ConcurrentGroups
{
public:
    explicit ConcurrentGroups(std::size_t n) : parent_(n)
    {
        parallelFor(n, [&](std::size_t i) { parent_[i] = static_cast<std::uint32_t>(i); });
    }

    std::uint32_t root(std::uint32_t i) const
    {
        for (;;)
        {
            const std::uint32_t p = load(i);
            if (p == i)
            {
                return i;
            }
            i = p;
        }
    }

    void unite(std::uint32_t a, std::uint32_t b)
    {
        for (;;)
        {
            a = root(a);
            b = root(b);
            if (a == b)
            {
                return;
            }
            if (a < b)
            {
                std::swap(a, b); // link the larger root a under the smaller b
            }
            std::uint32_t expected = a;
            if (std::atomic_ref<std::uint32_t>(parent_[a]).compare_exchange_weak(expected, b))
            {
                return;
            }
        }
    }

private:
    std::uint32_t load(std::uint32_t i) const
    {
        return std::atomic_ref<const std::uint32_t>(parent_[i]).load(std::memory_order_relaxed);
    }

    mutable std::vector<std::uint32_t> parent_;
};
} // namespace

std::size_t groundIsolatedGroups(const Particles& particles, const NeighbourList& neighbours,
                                 Scalar reLaplacian, std::vector<char>& isUnknown)
{
    const std::size_t n = particles.size();
    const auto takesPart = [&](const Neighbour& nb)
    { return nb.r < reLaplacian && particles.type[nb.j] != ParticleType::dummy; };

    // Connected groups of unknowns; grounded[i]: i has a Dirichlet neighbour.
    ConcurrentGroups groups(n);
    std::vector<char> grounded(n, 0);
    parallelFor(n, [&](std::size_t i)
    {
        if (!isUnknown[i])
        {
            return;
        }
        for (const Neighbour& nb : neighbours[i])
        {
            if (takesPart(nb))
            {
                if (isUnknown[nb.j])
                {
                    // Each pair of unknowns is in both rows (the list is symmetric and both
                    // have rows): linking it from the row of the larger index is enough.
                    if (nb.j < i)
                    {
                        groups.unite(static_cast<std::uint32_t>(i), nb.j);
                    }
                }
                else
                {
                    grounded[i] = 1;
                }
            }
        }
    });
    // A group is grounded when any member is (several threads may store the same 1).
    std::vector<std::uint32_t> rootOf(n);
    std::vector<char> rootGrounded(n, 0);
    parallelFor(n, [&](std::size_t i)
    {
        rootOf[i] = groups.root(static_cast<std::uint32_t>(i));
        if (isUnknown[i] && grounded[i])
        {
            std::atomic_ref<char>(rootGrounded[rootOf[i]]).store(1, std::memory_order_relaxed);
        }
    });
    const auto isolated = [&](std::size_t i) { return isUnknown[i] && !rootGrounded[rootOf[i]]; };
    if (parallelSum(n, [&](std::size_t i) { return isolated(i) ? 1.0 : 0.0; }) == 0)
    {
        return 0; // the usual case: every group touches the free surface
    }
    // Each isolated group's loosest particle (smallest number density, then smallest index).
    std::vector<std::int64_t> loosest(n, -1);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!isolated(i))
        {
            continue;
        }
        std::int64_t& l = loosest[rootOf[i]];
        if (l < 0 || particles.numberDensity[i] < particles.numberDensity[l])
        {
            l = static_cast<std::int64_t>(i);
        }
    }
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (loosest[i] >= 0)
        {
            isUnknown[loosest[i]] = 0;
            ++count;
        }
    }
    return count;
}
} // namespace mps
