// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulation/physicsFault.hpp"

#include "core/Log.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mps
{
namespace
{
constexpr std::size_t worstShown = 5;

bool finite(const Vector& v) { return v.allFinite(); }

std::string describeParticle(const Particles& p, std::size_t i)
{
    return format("    id %lld at (%g %g %g) m, velocity (%g %g %g) m/s, pressure %g Pa, "
                  "number density %g\n",
                  static_cast<long long>(p.id[i]), p.position[i][0], p.position[i][1],
                  p.position[i][2], p.velocity[i][0], p.velocity[i][1], p.velocity[i][2],
                  p.pressure[i], p.numberDensity[i]);
}
} // namespace

std::optional<std::string> physicsFault(const Particles& particles, double maxSpeed)
{
    std::vector<std::pair<double, std::size_t>> bad; // (badness, index)
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!particles.isFluid(i))
        {
            continue;
        }
        const bool sound = finite(particles.position[i]) && finite(particles.velocity[i]) &&
                           std::isfinite(particles.pressure[i]);
        const double speed = sound ? particles.velocity[i].norm() : INFINITY;
        if (speed > maxSpeed)
        {
            bad.emplace_back(speed, i);
        }
    }
    if (bad.empty())
    {
        return std::nullopt;
    }
    std::sort(bad.begin(), bad.end(), [](const auto& a, const auto& b) { return a > b; });
    std::string text = format("%zu fluid particles are not finite or faster than maxSpeed "
                              "%g m/s; the worst:\n",
                              bad.size(), maxSpeed);
    for (std::size_t k = 0; k < std::min(worstShown, bad.size()); ++k)
    {
        text += describeParticle(particles, bad[k].second);
    }
    text += "Advice: a smaller deltaT or maxCo (controlDict), the collision model or the mixed "
            "source term (mpsSchemes), or a larger maxSpeed if such speeds are physical.";
    return text;
}
} // namespace mps
