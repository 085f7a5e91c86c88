// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A fluid region of mpsParticleGen filled from a seed point, type `fill`: the lattice points
//  connected to the seed (through the 6 face neighbours in 3D, 4 in 2D) that every wall leaves
//  on its fluid side, up to a level, as water poured into a tank. Points within a surface
//  wall's clearance are on the fluid side: the fill holds them, and the generator drops them
//  as for any region. The seed may lie anywhere
//  in the fluid; it is moved to its nearest lattice point. The fill must stay inside the walls:
//  if it reaches the edge of every wall's lattice box, the walls do not enclose the seed below
//  the level, and that is an error naming where the fill got out.
//
//  Example
//      fluid:
//        - name: pool
//          type: fill
//          seed: [0.3, 0.07, 0.02]   # a point in the fluid
//          level: 0.05               # optional, m: highest z (y in 2D) of a fluid point
#include "dictionary/Dictionary.hpp"
#include "geometry/FluidRegion.hpp"

#include <cstdint>
#include <optional>
#include <unordered_set>

namespace mps
{
class FillFluid : public FluidRegion
{
public:
    FillFluid(const Dictionary& dict, const Lattice& lattice);

    void bindWalls(const std::vector<const WallGeometry*>& walls) override;
    IndexBox bounds() const override { return bounds_; }
    bool contains(const LatticeIndex& index) const override;

private:
    const Dictionary& dict() const { return dict_; }

    Dictionary dict_;
    Lattice lattice_;
    LatticeIndex seed_{};
    std::optional<int> levelIndex_;
    std::unordered_set<std::uint64_t> points_;
    IndexBox bounds_;
};
} // namespace mps
