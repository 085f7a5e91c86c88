// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/divergenceOfGradient.hpp"

#include "core/Parallel.hpp"
#include "kernel/weight.hpp"

#include <algorithm>
#include <utility>

namespace mps
{
namespace
{
//- The pairs both operators use: within re_grad and not coincident (divergence.hpp and
//  pressureGradient.hpp skip the same ones).
bool inGradient(const Neighbour& nb, Scalar re)
{
    return nb.r < re && nb.r >= minimumDistanceRatio * re;
}

struct Entry
{
    int column;
    Vector coefficient;
};

//- Row f of G as (unknown, coefficient vector) pairs sorted by unknown: c g_fj for each unknown
//  neighbour j, and c sum_j g_fj on f's own column if f is an unknown.
void gradientRow(std::size_t f, const Particles& particles, std::span<const Neighbour> neighbours,
                 const std::vector<std::int32_t>& unknownOf, const MpsParameters& parameters,
                 std::vector<Entry>& row)
{
    const Scalar re = parameters.reGradient;
    const Scalar c = parameters.dimension / parameters.reference.n0Gradient;
    const Vector xf = particles.position[f];
    row.clear();
    Vector self = Vector::Zero();
    for (const Neighbour& nb : neighbours)
    {
        if (!inGradient(nb, re))
        {
            continue;
        }
        const Vector g = c * weight(nb.r, re) / (nb.r * nb.r) * (particles.position[nb.j] - xf);
        self += g;
        if (unknownOf[nb.j] >= 0)
        {
            row.push_back({unknownOf[nb.j], g});
        }
    }
    if (unknownOf[f] >= 0)
    {
        row.push_back({unknownOf[f], self});
    }
    std::sort(row.begin(), row.end(),
              [](const Entry& a, const Entry& b) { return a.column < b.column; });
}

//- Whether some fluid particle other than i lies within re_grad of i (then i's column of G is
//  not empty). Pairs are symmetric, so i's own row answers it.
bool reachedByFluid(std::size_t i, const Particles& particles,
                    std::span<const Neighbour> neighbours, Scalar re)
{
    return std::any_of(neighbours.begin(), neighbours.end(), [&](const Neighbour& nb)
                       { return inGradient(nb, re) && particles.type[nb.j] == ParticleType::fluid; });
}
} // namespace

SparseMatrix gradientMatrix(const Particles& particles, const NeighbourList& neighbours,
                            const std::vector<std::int32_t>& unknownOf, std::size_t unknowns,
                            const MpsParameters& parameters,
                            std::vector<std::int32_t>* emptyColumns)
{
    const int d = parameters.dimension;
    std::vector<std::uint32_t> fluid;
    std::vector<std::uint32_t> unknownParticle(unknowns);
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.type[i] == ParticleType::fluid)
        {
            fluid.push_back(static_cast<std::uint32_t>(i));
        }
        if (unknownOf[i] >= 0)
        {
            unknownParticle[static_cast<std::size_t>(unknownOf[i])] =
                static_cast<std::uint32_t>(i);
        }
    }
    std::vector<char> reached(unknowns);
    parallelFor(unknowns, [&](std::size_t k)
    {
        const std::size_t i = unknownParticle[k];
        reached[k] = reachedByFluid(i, particles, neighbours[i], parameters.reGradient);
    });
    std::vector<std::int32_t> empty;
    for (std::size_t k = 0; k < unknowns; ++k)
    {
        if (!reached[k])
        {
            empty.push_back(static_cast<std::int32_t>(k));
        }
    }

    const std::size_t fluidRows = static_cast<std::size_t>(d) * fluid.size();
    SparseMatrix g(static_cast<Eigen::Index>(fluidRows + empty.size()),
                   static_cast<Eigen::Index>(unknowns));
    int* outer = g.outerIndexPtr();
    // Row lengths: each of a fluid particle's d rows has the same pattern.
    parallelFor(fluid.size(), [&](std::size_t a)
    {
        const std::size_t f = fluid[a];
        int count = unknownOf[f] >= 0;
        for (const Neighbour& nb : neighbours[f])
        {
            count += inGradient(nb, parameters.reGradient) && unknownOf[nb.j] >= 0;
        }
        for (int axis = 0; axis < d; ++axis)
        {
            outer[static_cast<std::size_t>(d) * a + axis + 1] = count;
        }
    });
    for (std::size_t e = 0; e < empty.size(); ++e)
    {
        outer[fluidRows + e + 1] = 1;
    }
    outer[0] = 0;
    for (std::size_t r = 0; r < fluidRows + empty.size(); ++r)
    {
        outer[r + 1] += outer[r];
    }
    g.resizeNonZeros(outer[fluidRows + empty.size()]);
    int* column = g.innerIndexPtr();
    double* value = g.valuePtr();
    parallelFor(fluid.size(), [&](std::size_t a)
    {
        thread_local std::vector<Entry> row;
        gradientRow(fluid[a], particles, neighbours[fluid[a]], unknownOf, parameters, row);
        for (int axis = 0; axis < d; ++axis)
        {
            int next = outer[static_cast<std::size_t>(d) * a + axis];
            for (const Entry& entry : row)
            {
                column[next] = entry.column;
                value[next++] = entry.coefficient[axis];
            }
        }
    });
    for (std::size_t e = 0; e < empty.size(); ++e)
    {
        column[outer[fluidRows + e]] = empty[e];
        value[outer[fluidRows + e]] = 1.0;
    }
    if (emptyColumns)
    {
        *emptyColumns = std::move(empty);
    }
    return g;
}

void PressurePoissonSystem::assembleDivergenceOfGradient(const Particles& particles,
                                                         const NeighbourList& neighbours,
                                                         const std::vector<Scalar>& source,
                                                         const MpsParameters& parameters,
                                                         Scalar stabilization)
{
    std::vector<std::int32_t> empty;
    const SparseMatrix g =
        gradientMatrix(particles, neighbours, unknownOf_, unknownCount(), parameters, &empty);
    // Eigen sorts the columns of a sparse product's rows (and of a sum's), as the solvers expect.
    SparseMatrix gtg = SparseMatrix(g.transpose()) * g;
    if (stabilization > 0)
    {
        assemblePairLaplacian(particles, neighbours, source, parameters,
                              PressureLaplacian::standard);
        matrix_ = gtg + stabilization * matrix_;
    }
    else
    {
        matrix_ = std::move(gtg);
    }
    rhs_.resize(static_cast<Eigen::Index>(unknownCount()));
    parallelFor(unknownCount(), [&](std::size_t k)
                { rhs_[static_cast<Eigen::Index>(k)] = source[particleOf_[k]]; });
    for (const std::int32_t k : empty)
    {
        rhs_[k] = 0; // acts on no fluid particle: P = 0 (without stabilization)
    }
}

} // namespace mps
