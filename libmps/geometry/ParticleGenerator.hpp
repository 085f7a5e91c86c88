// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The initial particle set of a case from system/particleGenDict: wall and dummy particles of
//  every wall, then fluid particles, on one lattice of spacing l0. A lattice point holds at most
//  one particle (the identity is the integer lattice index, never a float comparison):
//  - a point claimed by several walls keeps the place of the first, but is a `wall` particle
//    if any of them puts it on layer 0 (wall beats dummy);
//  - a fluid point is a point of a fluid region that no wall takes as a particle and that
//    every wall leaves on its fluid side: inside the tank, outside any obstacle's solid, and
//    not within a surface wall's clearance of its surface. The other points of the region are
//    dropped and counted in the report (droppedInWalls, droppedNearWalls).
//  Particles come walls first, region by region in lattice order (i fastest, then j, then k),
//  then fluid in the same way, with ids 0..N-1, so the same dictionary always gives the same
//  file. Every key is read and checked before any particle is made; unknown keys are errors.
//
//  Example (system/particleGenDict of damBreak, the paper's model 1: 15,200 fluid, 56,295
//  wall and dummy particles, 71,495 in all)
//      dimension: 3             # 2 or 3 (2D: lattice in x-y, z = 0)
//      spacing: 0.0073          # l0 [m], > 0
//      origin: [0, 0, 0]        # optional; the lattice is origin + l0*(i, j, k)
//      walls:
//        - name: tank
//          type: box
//          min: [0, 0, 0]
//          max: [0.584, 0.146, 0.584]
//          solid: outside       # outside (a tank: fluid inside) | inside (an obstacle)
//          layers: 3            # first layer wall, the rest dummy; default 3
//          open: [zMax]         # optional faces with no wall: xMin xMax yMin yMax zMin zMax
//      fluid:
//        - name: column
//          type: box
//          min: [0, 0, 0]
//          max: [0.146, 0.146, 0.292]
#include "dictionary/Dictionary.hpp"
#include "geometry/GenerationReport.hpp"
#include "geometry/GeometryRegistry.hpp"
#include "particles/Particles.hpp"

#include <memory>
#include <vector>

namespace mps
{
struct GeneratedParticles
{
    Particles particles;
    GenerationReport report;
};

class ParticleGenerator
{
public:
    //- Reads and checks the whole dictionary; throws InputError naming file:line:col.
    explicit ParticleGenerator(const Dictionary& dict,
                               const GeometryRegistry& registry = GeometryRegistry::standard());

    const Lattice& lattice() const { return lattice_; }

    //- The particles and their counts. A fluid region left without particles is an error: it
    //  is nearly always a box placed in a wall or outside the tank.
    GeneratedParticles generate() const;

private:
    struct Claims;
    void addWall(std::size_t w, Claims& claims, GeneratedParticles& result) const;
    void addFluid(std::size_t f, Claims& claims, GeneratedParticles& result) const;
    bool fluidMayTake(const LatticeIndex& index) const;
    //- Of a point that fluid may not take: is it only within walls' clearances (not a lattice
    //  particle of any wall)?
    bool nearWall(const LatticeIndex& index) const;

    Lattice lattice_;
    std::vector<std::unique_ptr<WallGeometry>> walls_;
    std::vector<std::unique_ptr<FluidRegion>> fluid_;
    std::vector<Dictionary> fluidDicts_;
};
} // namespace mps
