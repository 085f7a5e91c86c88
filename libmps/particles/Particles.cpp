// SPDX-License-Identifier: GPL-3.0-or-later
#include "particles/Particles.hpp"

#include "core/Parallel.hpp"

namespace mps
{
namespace
{
//- f(array) for each array that is empty unless a scheme fills it and that one has filled (it
//  holds one value per particle then).
template<class F>
void forEachOptionalArray(Particles& particles, F f)
{
    for (const OptionalArray& array : optionalArrays)
    {
        std::vector<Scalar>& values = particles.*array.values;
        if (!values.empty())
        {
            f(values);
        }
    }
}
} // namespace

void Particles::reserve(std::size_t n)
{
    position.reserve(n);
    velocity.reserve(n);
    pressure.reserve(n);
    numberDensity.reserve(n);
    type.reserve(n);
    id.reserve(n);
    forEachOptionalArray(*this, [n](std::vector<Scalar>& values)
                         { values.reserve(n); });
}

void Particles::resize(std::size_t n)
{
    position.resize(n, Vector::Zero());
    velocity.resize(n, Vector::Zero());
    pressure.resize(n, 0.0);
    numberDensity.resize(n, 0.0);
    type.resize(n, ParticleType::fluid);
    id.resize(n, 0);
    forEachOptionalArray(*this, [n](std::vector<Scalar>& values)
                         { values.resize(n, 0.0); });
}

void Particles::add(const Vector& x, ParticleType t)
{
    // Ids are handed out in creation order; generators create every particle through add().
    const auto next = static_cast<Label>(id.size());
    position.push_back(x);
    velocity.push_back(Vector::Zero());
    pressure.push_back(0.0);
    numberDensity.push_back(0.0);
    type.push_back(t);
    id.push_back(next);
    forEachOptionalArray(*this, [](std::vector<Scalar>& values)
                         { values.push_back(0.0); });
}

namespace
{
//- values[k] <- values[order[k]], gathered in parallel into a scratch array that is then swapped
//  in. The scratch (one per element type and thread) keeps its capacity from call to call, so
//  the reordering of every step allocates nothing.
template<class T, class Index>
void permuteArray(std::vector<T>& values, std::span<const Index> order)
{
    thread_local std::vector<T> scratch;
    // A reference, so that the worker threads write to this thread's scratch, not their own.
    std::vector<T>& permuted = scratch;
    permuted.resize(order.size());
    parallelFor(order.size(), [&](std::size_t k) { permuted[k] = values[order[k]]; });
    values.swap(permuted);
}

template<class Index>
void permuteAll(Particles& particles, std::span<const Index> order)
{
    permuteArray(particles.position, order);
    permuteArray(particles.velocity, order);
    permuteArray(particles.pressure, order);
    permuteArray(particles.numberDensity, order);
    permuteArray(particles.type, order);
    permuteArray(particles.id, order);
    forEachOptionalArray(particles, [order](std::vector<Scalar>& values)
                         { permuteArray(values, order); });
}
} // namespace

void Particles::permute(const std::vector<std::size_t>& order)
{
    permuteAll(*this, std::span<const std::size_t>(order));
}

void Particles::permute(std::span<const std::uint32_t> order)
{
    permuteAll(*this, order);
}

template<class T>
void copyArray(const std::vector<T>& from, std::vector<T>& to)
{
    to.resize(from.size());
    parallelFor(from.size(), [&](std::size_t i) { to[i] = from[i]; }, Schedule::fixed);
}
// The one used outside this file (positions kept before a step).
template void copyArray(const std::vector<Vector>&, std::vector<Vector>&);

void copyParticles(const Particles& from, Particles& to)
{
    to.dimension = from.dimension;
    copyArray(from.position, to.position);
    copyArray(from.velocity, to.velocity);
    copyArray(from.pressure, to.pressure);
    copyArray(from.numberDensity, to.numberDensity);
    copyArray(from.type, to.type);
    copyArray(from.id, to.id);
    for (const OptionalArray& array : optionalArrays)
    {
        copyArray(from.*array.values, to.*array.values);
    }
}

Scalar maxFluidSpeed(const Particles& particles)
{
    return parallelMax(particles.size(), [&](std::size_t i)
                       { return particles.isFluid(i) ? particles.velocity[i].norm() : 0.0; });
}

std::array<std::size_t, 3> Particles::countByType() const
{
    std::array<std::size_t, 3> counts{0, 0, 0};
    for (const auto t : type)
    {
        ++counts[static_cast<int>(t)];
    }
    return counts;
}
ParticleBox wallBoundingBox(const Particles& particles)
{
    ParticleBox box;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!particles.isFluid(i))
        {
            box.low = box.low.cwiseMin(particles.position[i]);
            box.high = box.high.cwiseMax(particles.position[i]);
        }
    }
    return box;
}
} // namespace mps
