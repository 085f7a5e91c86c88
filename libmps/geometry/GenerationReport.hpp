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
