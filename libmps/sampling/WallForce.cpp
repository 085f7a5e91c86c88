// SPDX-License-Identifier: GPL-3.0-or-later
//- force: the pressure force of the fluid on named groups of wall particles, each group the
//  first-layer `wall` particles inside a box (ends included). Approximation: each wall particle
//  stands for a patch of the wall face of area l0^(d-1) (l0^2 in 3D; in 2D l0, a force per unit
//  depth) with its particle pressure p_i, pushing along -n_i, the unit normal out of the solid:
//      F = - sum_i p_i l0^(d-1) n_i
//  n_i points away from the solid particles (wall and dummy) within 2.1 l0 of i, found once on
//  the first sample (walls do not move) and kept by particle id. On a flat face this is the exact
//  face normal; at an edge or corner the particle's normal is diagonal and its single patch
//  undercounts the area of the two faces it joins (by up to l0^2/2 per edge particle), so a small
//  body's force is underestimated by about l0 / its size. Shear (viscous) stress is left out.
//  A plate one particle thick has no defined side and gets n = 0.
//
//  Example (system/sampleDict)
//      sets:
//          force:
//              type: force
//              groups:                 # columns <group>_Fx, <group>_Fy, <group>_Fz (N)
//                  box:
//                      min: [0.66, 0.29, -0.01]
//                      max: [0.83, 0.71, 0.17]
#include "kernel/weight.hpp"
#include "sampling/Probe.hpp"

#include <unordered_map>

namespace mps
{
namespace
{
struct WallGroup
{
    std::string name;
    Vector min;
    Vector max;
    bool contains(const Vector& x) const
    {
        return (x.array() >= min.array()).all() && (x.array() <= max.array()).all();
    }
};

bool overlaps(const WallGroup& group, const ProbeDomain& domain)
{
    for (int d = 0; d < domain.dimension; ++d)
    {
        if (group.max[d] < domain.low[d] || group.min[d] > domain.high[d])
        {
            return false;
        }
    }
    return true;
}

class WallForce : public Probe
{
public:
    WallForce(const Dictionary& dict, const ProbeDomain& domain)
    {
        const Dictionary groups = dict.subDict("groups");
        for (const std::string& name : groups.keys())
        {
            const Dictionary group = groups.subDict(name);
            groups_.push_back({name, group.get<Vector>("min"), group.get<Vector>("max")});
            if (!overlaps(groups_.back(), domain))
            {
                group.error("min", "the box lies outside the domain, the walls' bounding box " +
                                       domain.describe() + ": it holds no wall particle");
            }
        }
        if (groups_.empty())
        {
            dict.error("groups", "expected at least one group {min: [...], max: [...]}");
        }
    }

    std::vector<std::string> columns() const override
    {
        std::vector<std::string> names;
        for (const auto& group : groups_)
        {
            for (const char* axis : {"_Fx", "_Fy", "_Fz"})
            {
                names.push_back(group.name + axis);
            }
        }
        return names;
    }

    std::vector<double> sample(const Particles& particles, double l0) const override
    {
        const double area = particles.dimension == 3 ? l0 * l0 : l0;
        std::vector<double> values;
        for (const auto& group : groups_)
        {
            Vector force = Vector::Zero();
            for (std::size_t i = 0; i < particles.size(); ++i)
            {
                const bool member = particles.type[i] == ParticleType::wall &&
                                    group.contains(particles.position[i]);
                if (member)
                {
                    force -= particles.pressure[i] * area * normal(particles, i, l0);
                }
            }
            values.insert(values.end(), {force[0], force[1], force[2]});
        }
        return values;
    }

private:
    //- n_i, computed for every wall particle of the groups on first use.
    const Vector& normal(const Particles& particles, std::size_t i, double l0) const
    {
        auto found = normals_.find(particles.id[i]);
        if (found == normals_.end())
        {
            findNormals(particles, l0);
            found = normals_.find(particles.id[i]);
        }
        return found->second;
    }

    void findNormals(const Particles& particles, double l0) const
    {
        const double re = 2.1 * l0;
        std::vector<std::size_t> solid;
        std::vector<std::size_t> members;
        for (std::size_t i = 0; i < particles.size(); ++i)
        {
            const Vector& x = particles.position[i];
            if (particles.isFluid(i))
            {
                continue;
            }
            for (const auto& group : groups_)
            {
                const WallGroup grown{"", group.min.array() - re, group.max.array() + re};
                if (grown.contains(x))
                {
                    solid.push_back(i);
                    if (particles.type[i] == ParticleType::wall && group.contains(x))
                    {
                        members.push_back(i);
                    }
                    break;
                }
            }
        }
        for (const std::size_t i : members)
        {
            Vector towardsSolid = Vector::Zero();
            for (const std::size_t j : solid)
            {
                const Vector offset = particles.position[j] - particles.position[i];
                const double r = offset.norm();
                if (j != i && r < re)
                {
                    towardsSolid += weight(r, re) * offset / r;
                }
            }
            //- Below 0.1 of one neighbour's pull: no side (a thin plate, an isolated particle).
            const bool sided = towardsSolid.norm() > 0.1 * weight(l0, re);
            normals_[particles.id[i]] = sided ? Vector(-towardsSolid.normalized()) : Vector::Zero();
        }
    }

    std::vector<WallGroup> groups_;
    //- Cache of the wall normals by particle id: a pure function of the fixed wall layout.
    mutable std::unordered_map<Label, Vector> normals_;
};
} // namespace

std::unique_ptr<Probe> makeWallForce(const std::string&, const Dictionary& dict,
                                     const ProbeContext& context)
{
    return std::make_unique<WallForce>(dict, context.domain);
}
} // namespace mps
