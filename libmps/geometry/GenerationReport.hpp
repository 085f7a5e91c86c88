// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  What mpsParticleGen made: particle counts per region and per type, and the bounding box. The
//  counts are the first thing to check against a paper (damBreak at l0 = L/20: 15,200 fluid and
//  56,295 wall+dummy particles), so they are printed and also written as YAML beside
//  0/particles.vtu, where scripts and tests can read them without parsing a VTU file.
//
//  Example (0/particleGen.yaml)
//      dimension: 3
//      spacing: 0.0073
//      particles: 71495
//      fluid: 15200
//      wall: 17701
//      dummy: 38594
//      regions:
//        - name: 'tank'
//          kind: wall
//          particles: 56295
//          fluid: 0
//          wall: 17701
//          dummy: 38594
//          onSurface: 0        # wall particles put on a curved surface (SurfaceGeometry.hpp)
//        - name: 'column'
//          kind: fluid
//          particles: 15200
//          fluid: 15200
//          wall: 0
//          dummy: 0
//          droppedInWalls: 2881  # the box's points on the tank's wall planes
//          droppedNearWalls: 0   # fluid-side points within a wall's clearance
#include "core/Types.hpp"
#include "particles/ParticleType.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace mps
{
//- Particle counts indexed by ParticleType (fluid, wall, dummy).
using TypeCount = std::array<std::size_t, 3>;

struct RegionCount
{
    std::string name;
    std::string kind; // "wall" (an entry of walls) or "fluid" (an entry of fluid)
    TypeCount count{0, 0, 0};
    //- A fluid region's lattice points that are no fluid particle: taken by a wall (in its
    //  solid or on its particle layers), or on the fluid side but closer to a wall's surface
    //  than its clearance (a wall particle on the surface stands in for each of those).
    std::size_t droppedInWalls = 0;
    std::size_t droppedNearWalls = 0;
    //- A wall's particles put on its surface in place of fluid-side lattice points within its
    //  clearance, whether or not a fluid region holds them (included in count).
    std::size_t onSurface = 0;

    std::size_t total() const { return count[0] + count[1] + count[2]; }
    std::size_t& operator[](ParticleType t) { return count[static_cast<int>(t)]; }
    std::size_t operator[](ParticleType t) const { return count[static_cast<int>(t)]; }
};

struct GenerationReport
{
    int dimension = 3;
    Scalar spacing = 0;
    Vector origin = Vector::Zero();
    //- Walls in dictionary order, then fluid regions; a particle counts for the region that
    //  made it first.
    std::vector<RegionCount> regions;
    Vector boundsMin = Vector::Zero();
    Vector boundsMax = Vector::Zero();
    //- Regions that made no particles of their own or overlap earlier ones (not errors: a
    //  block resting on a tank floor shares the floor's points).
    std::vector<std::string> warnings;

    //- Counts over all regions.
    RegionCount all() const;
};

//- The report as a table for the log.
std::string reportText(const GenerationReport& report);
//- The report as a YAML document (0/particleGen.yaml).
std::string reportYaml(const GenerationReport& report);
} // namespace mps
