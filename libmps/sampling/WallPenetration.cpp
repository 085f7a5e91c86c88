// SPDX-License-Identifier: GPL-3.0-or-later
//- wallPenetration: fluid particles that have gone into a wall. Wall particles form the first
//  layer of a wall and dummy particles the layers behind it, so a fluid particle on the fluid
//  side is nearer to a wall particle (1 l0) than to any dummy (2 l0 or more); one whose nearest
//  wall or dummy particle is a dummy has crossed the middle between the first and second layer.
//  Column:
//      throughWall   the number of such fluid particles
//  Only wall and dummy particles within 2 l0 are looked at: a fluid particle farther from all
//  of them is not in a wall. Fluid that leaves the walls' box altogether is removed by mpsFoam
//  and counted in its summary (`Removed`), not here.
//
//  Example (system/sampleDict)
//      sets:
//          wallPenetration:
//              type: wallPenetration
#include "neighbour/CellList.hpp"
#include "sampling/Probe.hpp"

#include <limits>

namespace mps
{
namespace
{
class WallPenetration : public Probe
{
public:
    std::vector<std::string> columns() const override { return {"throughWall"}; }

    std::vector<double> sample(const Particles& particles, double l0) const override
    {
        const double reach = 2 * l0;
        CellList cells;
        cells.build(particles.position, reach, particles.dimension);
        long through = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (!particles.isFluid(i))
            {
                continue;
            }
            double nearest = std::numeric_limits<double>::infinity();
            bool nearestIsDummy = false;
            cells.forEachCandidate(particles.position[i], [&](std::size_t j)
            {
                if (particles.isFluid(j))
                {
                    return;
                }
                const double r = (particles.position[j] - particles.position[i]).norm();
                if (r < reach && r < nearest)
                {
                    nearest = r;
                    nearestIsDummy = particles.type[j] == ParticleType::dummy;
                }
            });
            through += nearestIsDummy;
        }
        return {double(through)};
    }
};
} // namespace

std::unique_ptr<Probe> makeWallPenetration(const std::string&, const Dictionary& dict)
{
    dict.found("type");
    return std::make_unique<WallPenetration>();
}
} // namespace mps
