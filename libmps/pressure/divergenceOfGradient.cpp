// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/divergenceOfGradient.hpp"

#include "core/Parallel.hpp"
#include "kernel/weight.hpp"
#include "operators/correctedPressureGradient.hpp"

#include <Eigen/LU>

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

//- The pair vectors a_j of row f, (G P)_f = sum_j a_j (P_j +- P_f): for symmetric
//  c w r_fj / |r_fj|^2 over every neighbour (dummies at P = 0); for corrected
//  C_f^-1 / n0 w r_fj / |r_fj|^2 over the fluid and wall neighbours, or the plain d/n0 where C_f
//  is nearly singular (correctedPressureGradient.hpp, there with eq. 7, which is not linear).
void pairVectors(std::size_t f, const Particles& particles, std::span<const Neighbour> neighbours,
                 const MpsParameters& parameters, GradientVariant variant,
                 std::vector<std::pair<std::uint32_t, Vector>>& pairs)
{
    const Scalar re = parameters.reGradient;
    const Scalar n0 = parameters.reference.n0Gradient;
    const Vector xf = particles.position[f];
    pairs.clear();
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
    for (const Neighbour& nb : neighbours)
    {
        const bool dummy = particles.type[nb.j] == ParticleType::dummy;
        if (!inGradient(nb, re) || (variant == GradientVariant::corrected && dummy))
        {
            continue;
        }
        const Vector r = particles.position[nb.j] - xf;
        const Vector a = weight(nb.r, re) / (nb.r * nb.r) * r;
        moment += a * r.transpose();
        pairs.emplace_back(nb.j, a);
    }
    Eigen::Matrix3d scale = Eigen::Matrix3d::Identity() * (parameters.dimension / n0);
    if (variant == GradientVariant::corrected)
    {
        moment /= n0;
        if (invertibleMoment(moment, parameters.dimension))
        {
            scale = moment.inverse() / n0;
        }
    }
    for (auto& pair : pairs)
    {
        pair.second = scale * pair.second;
    }
}

//- Row f of G as (unknown, coefficient vector) pairs sorted by unknown: a_j for each unknown
//  neighbour j, and on f's own column (if f is an unknown) +sum_j a_j (symmetric, the sum
//  form of eq. 8) or -sum_j a_j (corrected, the difference form).
void gradientRow(std::size_t f, const Particles& particles, std::span<const Neighbour> neighbours,
                 const std::vector<std::int32_t>& unknownOf, const MpsParameters& parameters,
                 GradientVariant variant, std::vector<Entry>& row)
{
    thread_local std::vector<std::pair<std::uint32_t, Vector>> pairs;
    pairVectors(f, particles, neighbours, parameters, variant, pairs);
    row.clear();
    Vector self = Vector::Zero();
    for (const auto& [j, a] : pairs)
    {
        self += a;
        if (unknownOf[j] >= 0)
        {
            row.push_back({unknownOf[j], a});
        }
    }
    if (unknownOf[f] >= 0)
    {
        row.push_back({unknownOf[f], variant == GradientVariant::symmetric ? self : Vector(-self)});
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
                       {
                           return inGradient(nb, re) &&
                                  particles.type[nb.j] == ParticleType::fluid;
                       });
}
} // namespace

SparseMatrix gradientMatrix(const Particles& particles, const NeighbourList& neighbours,
                            const std::vector<std::int32_t>& unknownOf,
                            const std::vector<std::uint32_t>& particleOf,
                            const MpsParameters& parameters, GradientVariant variant,
                            std::vector<std::int32_t>* emptyColumns,
                            std::vector<std::uint32_t>* fluidOfRow)
{
    const int d = parameters.dimension;
    const std::size_t unknowns = particleOf.size();
    std::vector<std::uint32_t> fluid;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.type[i] == ParticleType::fluid)
        {
            fluid.push_back(static_cast<std::uint32_t>(i));
        }
    }
    std::vector<char> reached(unknowns);
    parallelFor(unknowns, [&](std::size_t k)
    {
        const std::size_t i = particleOf[k];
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
            count += inGradient(nb, parameters.reGradient) && unknownOf[nb.j] >= 0 &&
                     (variant == GradientVariant::symmetric ||
                      particles.type[nb.j] != ParticleType::dummy);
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
        gradientRow(fluid[a], particles, neighbours[fluid[a]], unknownOf, parameters, variant, row);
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
    if (fluidOfRow)
    {
        *fluidOfRow = std::move(fluid);
    }
    return g;
}

void PressurePoissonSystem::assembleDivergenceOfGradient(const Particles& particles,
                                                         const NeighbourList& neighbours,
                                                         const std::vector<Scalar>& source,
                                                         const MpsParameters& parameters,
                                                         const ProjectionSettings& projection)
{
    std::vector<std::int32_t> empty;
    gradient_ = gradientMatrix(particles, neighbours, unknownOf_, particleOf_, parameters,
                               projection.gradient, &empty, &fluidOfRow_);
    // Eigen sorts the columns of a sparse product's rows (and of a sum's), as the solvers expect.
    SparseMatrix gtg = SparseMatrix(gradient_.transpose()) * gradient_;
    if (projection.stabilization > 0)
    {
        assemblePairLaplacian(particles, neighbours, source, parameters,
                              PressureLaplacian::standard);
        matrix_ = gtg + projection.stabilization * matrix_;
    }
    else
    {
        matrix_ = std::move(gtg);
    }
    // b = source + (rho/dt) G^T u*: G^T u* = -D u*, the divergence whose transpose G is.
    const int d = parameters.dimension;
    Eigen::VectorXd velocity(gradient_.rows());
    velocity.setZero();
    parallelFor(fluidOfRow_.size(), [&](std::size_t a)
    {
        for (int axis = 0; axis < d; ++axis)
        {
            velocity[static_cast<Eigen::Index>(d * a + axis)] =
                particles.velocity[fluidOfRow_[a]][axis];
        }
    });
    rhs_ = projection.velocityFactor * (gradient_.transpose() * velocity);
    parallelFor(unknownCount(), [&](std::size_t k)
                { rhs_[static_cast<Eigen::Index>(k)] += source[particleOf_[k]]; });
    for (const std::int32_t k : empty)
    {
        rhs_[k] = 0; // acts on no fluid particle: P = 0 (without stabilization)
    }
}

void PressurePoissonSystem::projectionCorrection(const Eigen::VectorXd& pressure,
                                                 int dimension, Scalar factor,
                                                 std::vector<Vector>& velocity) const
{
    const Eigen::VectorXd gp = gradient_ * pressure;
    parallelFor(fluidOfRow_.size(), [&](std::size_t a)
    {
        for (int axis = 0; axis < dimension; ++axis)
        {
            velocity[fluidOfRow_[a]][axis] -=
                factor * gp[static_cast<Eigen::Index>(dimension * a + axis)];
        }
    });
}

} // namespace mps
