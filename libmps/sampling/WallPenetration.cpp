// SPDX-License-Identifier: GPL-3.0-or-later
//- wallPenetration: fluid particles that have gone into a wall. Wall particles form the first
//  layer of a wall and dummy particles the layers behind it, so a fluid particle on the fluid
//  side is nearer to a wall particle (1 l0) than to any dummy (2 l0 or more); one whose nearest
//  wall or dummy particle is a dummy has crossed the middle between the first and second layer.
//  Not so at the top of a wall whose end is open (a tank's rim): water thrown over it rests on
//  the end face, nearest to a dummy of the top row while no wall or dummy particle lies above
//  it. Such a particle is on the wall's top, not in the wall, and is counted apart.
//  Columns:
//      throughWall   fluid particles nearer a dummy than a wall particle, with a wall or dummy
//                    particle within 2 l0 above them (along -g): in a wall
//      onWallTop     fluid particles nearer a dummy, with none above them: on a wall's end face
//  Only wall and dummy particles within 2 l0 are looked at: a fluid particle farther from all
//  of them is not in a wall. Fluid that leaves the walls' box altogether is removed by mpsFoam
//  and counted in its summary (`Removed`), not here.
//
//  Example (system/sampleDict)
//      sets:
//          wallPenetration:
//              type: wallPenetration
#include "boundary/openTop.hpp"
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
    explicit WallPenetration(const Vector& g) : up_(g.norm() > 0 ? Vector(-g / g.norm()) : Vector::Zero()) {}

    std::vector<std::string> columns() const override { return {"throughWall", "onWallTop"}; }

    std::vector<double> sample(const Particles& particles, double l0) const override
    {
        const double reach = openTopReach * l0;
        CellList cells;
        cells.build(particles.position, reach, particles.dimension);
        long through = 0, onTop = 0;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            if (!particles.isFluid(i))
            {
                continue;
            }
            double nearest = std::numeric_limits<double>::infinity();
            bool nearestIsDummy = false;
            // Without gravity there is no top: every such particle is in a wall.
            bool isUnderBoundary = up_.isZero();
            cells.forEachCandidate(particles.position[i], [&](std::size_t j)
            {
                if (particles.isFluid(j))
                {
                    return;
                }
                const Vector d = particles.position[j] - particles.position[i];
                const double r = d.norm();
                if (r >= reach)
                {
                    return;
                }
                isUnderBoundary = isUnderBoundary || mps::boundaryAbove(d, up_, reach);
                if (r < nearest)
                {
                    nearest = r;
                    nearestIsDummy = particles.type[j] == ParticleType::dummy;
                }
            });
            through += nearestIsDummy && isUnderBoundary;
            onTop += nearestIsDummy && !isUnderBoundary;
        }
        return {double(through), double(onTop)};
    }

private:
    Vector up_; // -g / |g|
};
} // namespace

std::unique_ptr<Probe> makeWallPenetration(const std::string&, const Dictionary& dict,
                                           const ProbeContext& context)
{
    dict.found("type");
    return std::make_unique<WallPenetration>(context.g);
}
} // namespace mps
