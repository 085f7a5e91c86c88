// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/FillFluid.hpp"

#include "core/Log.hpp"
#include "dictionary/Dictionary.hpp"
#include "geometry/WallGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace mps
{
namespace
{
std::string pointText(const Vector& x, int dimension)
{
    return dimension == 3 ? format("(%.6g, %.6g, %.6g)", x[0], x[1], x[2])
                          : format("(%.6g, %.6g)", x[0], x[1]);
}
} // namespace

FillFluid::FillFluid(const Dictionary& dict, const Lattice& lattice)
    : FluidRegion(dict), dict_(dict), lattice_(lattice)
{
    const Vector seed = lattice.readPoint(dict, "seed");
    for (int axis = 0; axis < lattice.dimension(); ++axis)
    {
        seed_[axis] = static_cast<int>(
            std::lround((seed[axis] - lattice.origin()[axis]) / lattice.spacing()));
    }
    if (dict.found("level"))
    {
        const int up = lattice.dimension() - 1;
        const Scalar level = dict.get<double>("level");
        // 0.01 l0 of slack, as for box faces: a level typed as 0.292 = 40 * 0.0073 keeps k = 40.
        levelIndex_ = static_cast<int>(
            std::floor((level - lattice.origin()[up]) / lattice.spacing() + 0.01));
    }
}

void FillFluid::bindWalls(const std::vector<const WallGeometry*>& walls)
{
    const int dimension = lattice_.dimension();
    const int up = dimension - 1;
    IndexBox enclosure{{0, 0, 0}, {-1, -1, -1}};
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        const IndexBox b = walls[w]->bounds();
        for (int axis = 0; axis < 3; ++axis)
        {
            enclosure.lo[axis] = w ? std::min(enclosure.lo[axis], b.lo[axis]) : b.lo[axis];
            enclosure.hi[axis] = w ? std::max(enclosure.hi[axis], b.hi[axis]) : b.hi[axis];
        }
    }
    // A point within a wall's clearance is on the fluid side: the fill passes through it and
    // holds it, so that the generator drops it and counts it (droppedNearWalls).
    const auto blockedBy = [&](const LatticeIndex& index) -> const WallGeometry*
    {
        for (const auto* wall : walls)
        {
            if (wall->layerOf(index) >= 0 && !wall->surfaceParticle(index))
            {
                return wall;
            }
        }
        return nullptr;
    };
    const auto seedText = pointText(lattice_.point(seed_), dimension);
    if (levelIndex_ && seed_[up] > *levelIndex_)
    {
        dict().error("seed", "the seed " + seedText + " lies above the level");
    }
    if (const auto* wall = blockedBy(seed_))
    {
        dict().error("seed", "the seed's lattice point " + seedText + " is not in the fluid: "
                             "wall '" + wall->name() + "' takes it");
    }

    std::deque<LatticeIndex> queue{seed_};
    points_.insert(Lattice::pack(seed_));
    bounds_ = IndexBox{seed_, seed_};
    while (!queue.empty())
    {
        const LatticeIndex index = queue.front();
        queue.pop_front();
        if (!enclosure.contains(index))
        {
            dict().error("seed", "the fill from " + seedText + " leaks out of the walls near " +
                                 pointText(lattice_.point(index), dimension) +
                                 ": the walls do not enclose the seed" +
                                 (levelIndex_ ? " below the level" : ""));
        }
        for (int axis = 0; axis < dimension; ++axis)
        {
            bounds_.lo[axis] = std::min(bounds_.lo[axis], index[axis]);
            bounds_.hi[axis] = std::max(bounds_.hi[axis], index[axis]);
            for (const int step : {-1, 1})
            {
                LatticeIndex next = index;
                next[axis] += step;
                if ((levelIndex_ && next[up] > *levelIndex_) || blockedBy(next) ||
                    !points_.insert(Lattice::pack(next)).second)
                {
                    continue;
                }
                queue.push_back(next);
            }
        }
    }
}

bool FillFluid::contains(const LatticeIndex& index) const
{
    return points_.count(Lattice::pack(index)) != 0;
}
} // namespace mps
