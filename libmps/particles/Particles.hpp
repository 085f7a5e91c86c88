// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The particle set as a structure of arrays: position, velocity, pressure, numberDensity, type
//  and id, unclippedPressure where the pressure is clipped and eddyViscosity where the
//  sub-particle-scale model is on. Each array name is also the particles.vtu array name. The
//  solver keeps particles ordered by neighbour-search cell for locality; `id` is the stable
//  identity across reorderings.
#include "core/Types.hpp"
#include "particles/ParticleType.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <cmath>
#include <vector>

namespace mps
{
struct Particles
{
    int dimension = 3;
    std::vector<Vector> position;
    std::vector<Vector> velocity;
    std::vector<Scalar> pressure;
    std::vector<Scalar> numberDensity;
    std::vector<ParticleType> type;
    std::vector<Label> id;
    //- The pressure equation's solution before `negativePressure: clip` set P < 0 to 0: the
    //  next solve's first guess (fewer PCG iterations than from the clipped pressure: at L/20
    //  13 % from 0.4 to 0.5 s, 4 % over the run to 1.0 s).
    //  Empty, or one value per particle; empty when nothing is clipped.
    std::vector<Scalar> unclippedPressure;
    //- nu_t (m^2/s) of subParticleScale at the last step's viscous term, 0 off the fluid:
    //  recomputed before each use, kept so that particles.vtu shows where the model acts.
    //  Empty, or one value per particle; empty without the model (a step clears one read from
    //  a file of a run with it).
    std::vector<Scalar> eddyViscosity;

    std::size_t size() const { return position.size(); }
    bool empty() const { return position.empty(); }

    void reserve(std::size_t n);
    void resize(std::size_t n);
    void clear() { resize(0); }
    //- Appends one particle at rest with zero pressure; its id is its creation index.
    void add(const Vector& x, ParticleType t);

    //- Reorders every array so that new index k holds old particle order[k]; an increasing
    //  order shorter than size() selects those particles.
    void permute(const std::vector<std::size_t>& order);
    void permute(std::span<const std::uint32_t> order);

    //- Number of particles of each type, indexed by ParticleType.
    std::array<std::size_t, 3> countByType() const;

    bool isFluid(std::size_t i) const { return type[i] == ParticleType::fluid; }
};

//- The arrays that stay empty unless a scheme fills them, each by its one name (the member's,
//  the particles.vtu array's): reordering, resizing, copying, writing and reading go through
//  this list, so a new optional array is named here once.
struct OptionalArray
{
    const char* name;
    std::vector<Scalar> Particles::*values;
};
inline constexpr std::array<OptionalArray, 2> optionalArrays{{
    {"unclippedPressure", &Particles::unclippedPressure},
    {"eddyViscosity", &Particles::eddyViscosity},
}};

//- to = from, every array copied in parallel (the solver keeps the state before each step, 5 MB
//  at L/20, for the fault report; copied serially it was about 0.5 % of a step).
void copyParticles(const Particles& from, Particles& to);

//- to = from for one array, copied in parallel; to keeps its capacity.
template<class T>
void copyArray(const std::vector<T>& from, std::vector<T>& to);

//- The largest fluid speed |u|: the Courant limit of the next step is taken from it.
Scalar maxFluidSpeed(const Particles& particles);

//- The axis-aligned box around the wall and dummy particles; empty (low > high) without any.
struct ParticleBox
{
    Vector low = Vector::Constant(INFINITY);
    Vector high = Vector::Constant(-INFINITY);
    bool empty() const { return (low.array() > high.array()).any(); }
};
ParticleBox wallBoundingBox(const Particles& particles);
} // namespace mps
