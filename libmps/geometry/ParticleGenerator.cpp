// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/ParticleGenerator.hpp"

#include <algorithm>
#include <set>
#include <unordered_map>

namespace mps
{
//- The lattice points that already hold a particle: packed index -> particle, and the region
//  that made each particle (its report row).
struct ParticleGenerator::Claims
{
    std::unordered_map<std::uint64_t, std::size_t> particle;
    std::vector<std::size_t> region;
};

namespace
{
void checkNameUnique(const Dictionary& dict, const std::string& name, std::set<std::string>& names)
{
    if (!names.insert(name).second)
    {
        dict.error("name", "region name '" + name + "' is used twice; names must be unique");
    }
}
} // namespace

ParticleGenerator::ParticleGenerator(const Dictionary& dict, const GeometryRegistry& registry)
    : lattice_(Lattice::read(dict))
{
    std::set<std::string> names;
    if (dict.found("walls"))
    {
        for (const auto& wallDict : dict.subDictList("walls"))
        {
            walls_.push_back(registry.newWall(wallDict, lattice_));
            checkNameUnique(wallDict, walls_.back()->name(), names);
        }
    }
    for (const auto& fluidDict : dict.subDictList("fluid"))
    {
        fluid_.push_back(registry.newFluid(fluidDict, lattice_));
        fluidDicts_.push_back(fluidDict);
        checkNameUnique(fluidDict, fluid_.back()->name(), names);
    }
    if (fluid_.empty())
    {
        dict.error("fluid", "expected at least one fluid region");
    }
    std::vector<const WallGeometry*> walls;
    for (const auto& wall : walls_)
    {
        walls.push_back(wall.get());
    }
    for (const auto& fluid : fluid_)
    {
        fluid->bindWalls(walls);
    }
    dict.checkUnknownKeys();
}

GeneratedParticles ParticleGenerator::generate() const
{
    GeneratedParticles result;
    auto& report = result.report;
    report.dimension = lattice_.dimension();
    report.spacing = lattice_.spacing();
    report.origin = lattice_.origin();
    result.particles.dimension = lattice_.dimension();

    Claims claims;
    for (std::size_t w = 0; w < walls_.size(); ++w)
    {
        addWall(w, claims, result);
    }
    for (std::size_t f = 0; f < fluid_.size(); ++f)
    {
        addFluid(f, claims, result);
    }

    const auto& position = result.particles.position;
    if (!position.empty())
    {
        report.boundsMin = report.boundsMax = position.front();
        for (const auto& x : position)
        {
            report.boundsMin = report.boundsMin.cwiseMin(x);
            report.boundsMax = report.boundsMax.cwiseMax(x);
        }
    }
    return result;
}

void ParticleGenerator::addWall(std::size_t w, Claims& claims, GeneratedParticles& result) const
{
    const WallGeometry& wall = *walls_[w];
    auto& regions = result.report.regions;
    const std::size_t r = regions.size();
    regions.push_back({wall.name(), "wall", {0, 0, 0}});
    auto& particles = result.particles;
    std::size_t shared = 0;
    Lattice::forEach(wall.bounds(), [&](const LatticeIndex& index)
    {
        const int layer = wall.layerOf(index);
        if (layer < 0 || layer >= wall.layers())
        {
            return;
        }
        const ParticleType type = layer == 0 ? ParticleType::wall : ParticleType::dummy;
        const auto [it, isNew] =
            claims.particle.try_emplace(Lattice::pack(index), particles.size());
        if (isNew)
        {
            const auto onSurface = wall.surfaceParticle(index);
            particles.add(onSurface ? *onSurface : lattice_.point(index), type);
            claims.region.push_back(r);
            ++regions[r][type];
            regions[r].onSurface += onSurface ? 1 : 0;
            return;
        }
        ++shared;
        if (type == ParticleType::wall && particles.type[it->second] == ParticleType::dummy)
        {
            // Wall beats dummy: the point is on the surface of this solid, so it must take part
            // in the pressure equation whichever wall made it first.
            particles.type[it->second] = ParticleType::wall;
            auto& owner = regions[claims.region[it->second]];
            --owner[ParticleType::dummy];
            ++owner[ParticleType::wall];
        }
    });
    auto& warnings = result.report.warnings;
    if (regions[r].total() == 0)
    {
        warnings.push_back("wall '" + wall.name() + "' made no particles of its own");
    }
    if (shared > 0)
    {
        warnings.push_back("wall '" + wall.name() + "' overlaps earlier walls on " +
                           std::to_string(shared) + " lattice points (they keep their place)");
    }
}

bool ParticleGenerator::fluidMayTake(const LatticeIndex& index) const
{
    return std::all_of(walls_.begin(), walls_.end(),
                       [&](const auto& wall) { return wall->layerOf(index) < 0; });
}

bool ParticleGenerator::nearWall(const LatticeIndex& index) const
{
    // Near, not in: no wall takes the point as a particle on its lattice place.
    return std::none_of(walls_.begin(), walls_.end(), [&](const auto& wall)
                        { return wall->layerOf(index) >= 0 && !wall->surfaceParticle(index); });
}

void ParticleGenerator::addFluid(std::size_t f, Claims& claims, GeneratedParticles& result) const
{
    const FluidRegion& fluid = *fluid_[f];
    auto& regions = result.report.regions;
    const std::size_t r = regions.size();
    regions.push_back({fluid.name(), "fluid", {0, 0, 0}});
    auto& particles = result.particles;
    const IndexBox bounds = fluid.bounds();
    std::size_t shared = 0;
    Lattice::forEach(bounds, [&](const LatticeIndex& index)
    {
        if (!fluid.contains(index))
        {
            return;
        }
        if (!fluidMayTake(index))
        {
            ++(nearWall(index) ? regions[r].droppedNearWalls : regions[r].droppedInWalls);
            return;
        }
        if (claims.particle.try_emplace(Lattice::pack(index), particles.size()).second)
        {
            particles.add(lattice_.point(index), ParticleType::fluid);
            claims.region.push_back(r);
            ++regions[r][ParticleType::fluid];
        }
        else
        {
            ++shared;
        }
    });
    if (shared > 0)
    {
        result.report.warnings.push_back("fluid region '" + fluid.name() + "' overlaps "
                                         "earlier fluid regions on " + std::to_string(shared) +
                                         " lattice points");
    }
    if (regions[r].total() == 0)
    {
        const Dictionary& dict = fluidDicts_[f];
        dict.error("", "'" + dict.path() + "': fluid region '" + fluid.name() +
                           "' holds no lattice points that are inside the tank and off the "
                           "walls (its bounding box has " + std::to_string(bounds.count()) +
                           " lattice points)");
    }
}
} // namespace mps
