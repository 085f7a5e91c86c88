// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary/dummyPressure.hpp"

#include "core/optionByName.hpp"
#include "core/Parallel.hpp"

#include <algorithm>

namespace mps
{
const std::vector<std::string>& dummyPressureNames()
{
    static const std::vector<std::string> names{"none", "nearestWall"};
    return names;
}

DummyPressure dummyPressure(const std::string& name)
{
    return optionByName<DummyPressure>(dummyPressureNames(), name);
}

void NearestWallPressure::findNearestWalls(const Particles& particles, const CellList& cells,
                                           Scalar reach)
{
    const Label largestId =
        particles.empty() ? 0 : *std::max_element(particles.id.begin(), particles.id.end());
    nearestWall_.assign(largestId + 1, -1);
    parallelFor(particles.size(), [&](std::size_t d)
    {
        if (particles.type[d] != ParticleType::dummy)
        {
            return;
        }
        Scalar nearest = reach * reach;
        Label& wall = nearestWall_[particles.id[d]];
        cells.forEachCandidate(particles.position[d], [&](std::uint32_t w)
        {
            if (particles.type[w] != ParticleType::wall)
            {
                return;
            }
            const Scalar r2 = (particles.position[w] - particles.position[d]).squaredNorm();
            if (r2 < nearest || (r2 == nearest && particles.id[w] < wall))
            {
                nearest = r2;
                wall = particles.id[w];
            }
        });
    });
}

void NearestWallPressure::assign(Particles& particles, const CellList& cells, Scalar reach)
{
    if (nearestWall_.empty())
    {
        findNearestWalls(particles, cells, reach);
    }
    // Where each wall particle sits after this step's reordering; walls never leave, and their
    // ids are below the largest id of the first call.
    indexOfId_.resize(nearestWall_.size());
    parallelFor(particles.size(), [&](std::size_t i)
    {
        if (particles.type[i] == ParticleType::wall)
        {
            indexOfId_[particles.id[i]] = i;
        }
    });
    parallelFor(particles.size(), [&](std::size_t d)
    {
        if (particles.type[d] == ParticleType::dummy)
        {
            const Label wall = nearestWall_[particles.id[d]];
            particles.pressure[d] = wall < 0 ? 0.0 : particles.pressure[indexOfId_[wall]];
        }
    });
}
} // namespace mps
