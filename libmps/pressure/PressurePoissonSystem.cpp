// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/PressurePoissonSystem.hpp"

#include "core/Parallel.hpp"
#include "kernel/weight.hpp"

#include <algorithm>

namespace mps
{
void PressurePoissonSystem::setUnknowns(const std::vector<char>& isUnknown)
{
    const std::size_t n = isUnknown.size();
    unknownOf_.assign(n, -1);
    particleOf_.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        if (isUnknown[i])
        {
            unknownOf_[i] = static_cast<std::int32_t>(particleOf_.size());
            particleOf_.push_back(static_cast<std::uint32_t>(i));
        }
    }
}

void PressurePoissonSystem::assemble(const Particles& particles, const NeighbourList& neighbours,
                                     const std::vector<Scalar>& source,
                                     const MpsParameters& parameters, PressureLaplacian kind,
                                     const ProjectionSettings& projection)
{
    if (kind == PressureLaplacian::divergenceOfGradient)
    {
        assembleDivergenceOfGradient(particles, neighbours, source, parameters, projection);
        return;
    }
    assemblePairLaplacian(particles, neighbours, source, parameters, kind);
}

void PressurePoissonSystem::assemblePairLaplacian(const Particles& particles,
                                                  const NeighbourList& neighbours,
                                                  const std::vector<Scalar>& source,
                                                  const MpsParameters& parameters,
                                                  PressureLaplacian kind)
{
    const std::size_t m = particleOf_.size();
    const Scalar re = parameters.reLaplacian;
    const LaplacianCoefficient coefficient = laplacianCoefficient(kind, parameters);
    const auto inLaplacian = [&](const Neighbour& nb)
    { return nb.r < re && particles.type[nb.j] != ParticleType::dummy; };

    matrix_.resize(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
    int* outer = matrix_.outerIndexPtr();
    // Row lengths: the diagonal plus every unknown neighbour.
    parallelFor(m, [&](std::size_t k)
    {
        int count = 1;
        for (const Neighbour& nb : neighbours[particleOf_[k]])
        {
            count += inLaplacian(nb) && unknownOf_[nb.j] >= 0;
        }
        outer[k + 1] = count;
    });
    outer[0] = 0;
    for (std::size_t k = 0; k < m; ++k)
    {
        outer[k + 1] += outer[k];
    }
    matrix_.resizeNonZeros(outer[m]);
    int* column = matrix_.innerIndexPtr();
    double* value = matrix_.valuePtr();
    rhs_.resize(static_cast<Eigen::Index>(m));

    parallelFor(m, [&](std::size_t k)
    {
        const std::size_t i = particleOf_[k];
        int next = outer[k] + 1;
        double diagonal = 0;
        for (const Neighbour& nb : neighbours[i])
        {
            if (!inLaplacian(nb))
            {
                continue;
            }
            const double a = coefficient(nb.r);
            diagonal += a;
            if (unknownOf_[nb.j] >= 0)
            {
                column[next] = unknownOf_[nb.j];
                value[next++] = -a;
            }
        }
        column[outer[k]] = static_cast<int>(k);
        value[outer[k]] = diagonal;
        // Eigen's algorithms expect sorted column indices within a row. Particles are ordered
        // by cell and rows are filled in cell order, so a row is nearly sorted already and an
        // insertion sort in place costs little (and allocates nothing).
        for (int e = outer[k] + 1; e < next; ++e)
        {
            const int col = column[e];
            const double val = value[e];
            int f = e;
            for (; f > outer[k] && column[f - 1] > col; --f)
            {
                column[f] = column[f - 1];
                value[f] = value[f - 1];
            }
            column[f] = col;
            value[f] = val;
        }
        rhs_[static_cast<Eigen::Index>(k)] = source[i];
    });
}

void PressurePoissonSystem::gather(const std::vector<Scalar>& pressure, Eigen::VectorXd& x) const
{
    x.resize(static_cast<Eigen::Index>(particleOf_.size()));
    parallelFor(particleOf_.size(), [&](std::size_t k)
                { x[static_cast<Eigen::Index>(k)] = pressure[particleOf_[k]]; });
}

void PressurePoissonSystem::scatter(const Eigen::VectorXd& x, std::vector<Scalar>& pressure) const
{
    parallelFor(particleOf_.size(), [&](std::size_t k)
                { pressure[particleOf_[k]] = x[static_cast<Eigen::Index>(k)]; });
}
} // namespace mps
