// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/pressurePoissonSource.hpp"

#include "core/Parallel.hpp"
#include "operators/divergence.hpp"
#include "operators/numberDensityRate.hpp"

#include <algorithm>

namespace mps
{
const std::vector<std::string>& sourceTermNames()
{
    static const std::vector<std::string> names{"numberDensity", "mixed", "higherOrder",
                                                "errorCompensating"};
    return names;
}

SourceTerm sourceTerm(const std::string& name)
{
    const auto& names = sourceTermNames();
    const auto found = std::find(names.begin(), names.end(), name);
    return static_cast<SourceTerm>(found == names.end() ? 0 : found - names.begin());
}

namespace
{
//- Runs b(i) over the unknowns: the variant is chosen once, outside the particle loop.
template<class Source>
void fill(const std::vector<char>& isUnknown, Scalar relaxation, std::vector<Scalar>& source,
          Source&& b)
{
    parallelFor(isUnknown.size(), [&](std::size_t i)
    {
        if (isUnknown[i])
        {
            source[i] = relaxation * b(i);
        }
    });
}
} // namespace

void pressurePoissonSource(const SourceTermSettings& settings, const Particles& particles,
                           const NeighbourList& neighbours, const std::vector<char>& isUnknown,
                           const MpsParameters& parameters, Scalar dt, std::vector<Scalar>& source)
{
    const Scalar n0 = parameters.reference.n0;
    const Scalar rho = parameters.rho;
    const Scalar re = parameters.reNumberDensity;
    const auto& x = particles.position;
    const auto& u = particles.velocity;
    const auto& n = particles.numberDensity;
    source.resize(particles.size());
    switch (settings.term)
    {
    case SourceTerm::numberDensity:
        fill(isUnknown, settings.relaxation, source,
             [&](std::size_t i) { return pressurePoissonSource(n[i], n0, rho, dt); });
        break;
    case SourceTerm::mixed:
        fill(isUnknown, settings.relaxation, source, [&](std::size_t i)
        {
            return mixedPressurePoissonSource(divergence(i, x, u, neighbours[i], parameters),
                                              n[i], n0, rho, dt, settings.mixedGamma);
        });
        break;
    case SourceTerm::higherOrder:
        fill(isUnknown, settings.relaxation, source, [&](std::size_t i)
        {
            return higherOrderPressurePoissonSource(
                numberDensityRate(i, x, u, neighbours[i], re), n0, rho, dt);
        });
        break;
    case SourceTerm::errorCompensating:
        fill(isUnknown, settings.relaxation, source, [&](std::size_t i)
        {
            return errorCompensatingPressurePoissonSource(
                numberDensityRate(i, x, u, neighbours[i], re), n[i], n0, rho, dt);
        });
        break;
    }
}
} // namespace mps
