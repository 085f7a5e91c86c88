// SPDX-License-Identifier: GPL-3.0-or-later
#include "operators/pressureGradient.hpp"

#include "core/Error.hpp"
#include "operators/correctedPressureGradient.hpp"
#include "kernel/weight.hpp"

#include <algorithm>

namespace mps
{
const std::vector<std::string>& gradientVariantNames()
{
    static const std::vector<std::string> names{"pMin", "symmetric", "corrected",
                                                "correctedFluid"};
    return names;
}

GradientVariant gradientVariant(const std::string& name)
{
    if (name == "symmetric")
    {
        return GradientVariant::symmetric;
    }
    if (name == "corrected")
    {
        return GradientVariant::corrected;
    }
    if (name == "correctedFluid")
    {
        return GradientVariant::correctedFluid;
    }
    if (name != "pMin")
    {
        throw Error("unknown gradient '" + name + "'");
    }
    return GradientVariant::pMin;
}

const char* name(GradientVariant variant)
{
    switch (variant)
    {
    case GradientVariant::pMin: return "pMin";
    case GradientVariant::symmetric: return "symmetric";
    case GradientVariant::corrected: return "corrected";
    case GradientVariant::correctedFluid: return "correctedFluid";
    }
    return "pMin";
}

bool isCorrected(GradientVariant variant)
{
    return variant == GradientVariant::corrected || variant == GradientVariant::correctedFluid;
}

Vector pressureGradient(std::size_t i, const Particles& particles,
                        std::span<const Neighbour> neighbours, const MpsParameters& parameters,
                        GradientVariant variant, bool dummiesCarryPressure,
                        CorrectedRepulsion repulsion)
{
    if (variant == GradientVariant::corrected)
    {
        return correctedPressureGradient(i, particles, neighbours, parameters, CorrectedFit::all,
                                         repulsion);
    }
    if (variant == GradientVariant::correctedFluid)
    {
        return correctedPressureGradient(i, particles, neighbours, parameters,
                                         CorrectedFit::fluid, repulsion);
    }
    const Scalar re = parameters.reGradient;
    const std::vector<Scalar>& p = particles.pressure;
    const auto carriesPressure = [&](std::uint32_t j)
    { return dummiesCarryPressure || particles.type[j] != ParticleType::dummy; };

    // The pressure that pairs are measured from: Pmin_i (eq. 7) or -P_i (eq. 8).
    Scalar reference = -p[i];
    if (variant == GradientVariant::pMin)
    {
        reference = p[i];
        for (const Neighbour& nb : neighbours)
        {
            if (nb.r < re && carriesPressure(nb.j))
            {
                reference = std::min(reference, p[nb.j]);
            }
        }
    }
    const Vector xi = particles.position[i];
    Vector sum = Vector::Zero();
    for (const Neighbour& nb : neighbours)
    {
        // Coincident pairs have no direction; the weight floor keeps w finite, skip r ~ 0.
        if (nb.r >= re || !carriesPressure(nb.j) || nb.r < minimumDistanceRatio * re)
        {
            continue;
        }
        const Vector rij = particles.position[nb.j] - xi;
        sum += (p[nb.j] - reference) * weight(nb.r, re) / (nb.r * nb.r) * rij;
    }
    return parameters.dimension / parameters.reference.n0Gradient * sum;
}
} // namespace mps
