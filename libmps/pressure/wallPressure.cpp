// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/wallPressure.hpp"

#include "core/Parallel.hpp"
#include "core/optionByName.hpp"

namespace mps
{
const std::vector<std::string>& wallPressureNames()
{
    static const std::vector<std::string> names{"zeroFlux", "hydrostatic"};
    return names;
}

WallPressure wallPressure(const std::string& name)
{
    return optionByName<WallPressure>(wallPressureNames(), name);
}

void addHydrostaticWallFlux(const Particles& particles, const NeighbourList& neighbours,
                            const std::vector<char>& isUnknown, const MpsParameters& parameters,
                            const LaplacianCoefficient& coefficient, std::vector<Scalar>& source)
{
    const Scalar re = parameters.reLaplacian;
    parallelFor(isUnknown.size(), [&](std::size_t i)
    {
        if (!isUnknown[i])
        {
            return;
        }
        Scalar flux = 0;
        for (const Neighbour& nb : neighbours[i])
        {
            if (nb.r < re && particles.type[nb.j] == ParticleType::dummy)
            {
                flux += coefficient(nb.r) *
                        parameters.g.dot(particles.position[nb.j] - particles.position[i]);
            }
        }
        source[i] += parameters.rho * flux;
    });
}
} // namespace mps
