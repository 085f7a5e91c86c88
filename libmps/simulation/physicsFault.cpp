// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulation/physicsFault.hpp"

#include "core/Log.hpp"
#include "core/Parallel.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mps
{
namespace
{
constexpr std::size_t worstShown = 5;

bool finite(const Vector& v) { return v.allFinite(); }

//- True when bad(i) holds for some particle. The checks run every step and almost always find
//  nothing: a parallel pass over the particles, so that the serial ranking runs only on a fault
//  (serial, the three scans were about 1 % of an L/20 step, twice that share on 2 threads).
template<class Bad>
bool anyParticle(const Particles& particles, Bad&& bad)
{
    return parallelMax(particles.size(), [&](std::size_t i) { return bad(i) ? 1.0 : 0.0; }) > 0;
}

//- A fluid particle whose state is not finite or is faster than maxSpeed.
bool tooFast(const Particles& p, std::size_t i, double maxSpeed, double& speed)
{
    const bool sound =
        finite(p.position[i]) && finite(p.velocity[i]) && std::isfinite(p.pressure[i]);
    speed = sound ? p.velocity[i].norm() : INFINITY;
    return p.isFluid(i) && speed > maxSpeed;
}

//- A fluid particle with n*/n0 above maxRatio (or not a number).
bool crowded(const Particles& p, std::size_t i, double n0, double maxRatio, double& ratio)
{
    ratio = p.numberDensity[i] / n0;
    return p.isFluid(i) && !(ratio <= maxRatio);
}

//- One line per particle. The number density as n*/n0, the ratio MPS reads as rho*/rho0 (n
//  itself depends on the radius and the spacing and says nothing alone).
std::string describeParticle(const Particles& p, std::size_t i, double n0)
{
    return format("    id %lld (%s) at (%g %g %g) m, velocity (%g %g %g) m/s, pressure %g Pa, "
                  "number density n*/n0 = %.3g",
                  static_cast<long long>(p.id[i]), name(p.type[i]), p.position[i][0], p.position[i][1],
                  p.position[i][2], p.velocity[i][0], p.velocity[i][1], p.velocity[i][2],
                  p.pressure[i], p.numberDensity[i] / n0);
}

//- (badness, particle index), worst first; non-finite badness sorts first.
using Ranking = std::vector<std::pair<double, std::size_t>>;

void sortWorstFirst(Ranking& bad)
{
    const auto key = [](double v) { return std::isnan(v) ? INFINITY : v; };
    std::sort(bad.begin(), bad.end(),
              [&](const auto& a, const auto& b) { return key(a.first) > key(b.first); });
}

//- The first worstShown particles of bad, one line each, with extra(i, badness) appended.
template<class Extra>
std::string listWorst(const Particles& particles, double n0, const Ranking& bad,
                      const Extra& extra)
{
    std::string text;
    for (std::size_t k = 0; k < std::min(worstShown, bad.size()); ++k)
    {
        text += describeParticle(particles, bad[k].second, n0) + extra(bad[k].first) + "\n";
    }
    return text;
}

double limitOrDefault(const Dictionary& dict, const std::string& key, double value)
{
    return dict.getOrDefault<double>(key, value, positive());
}
} // namespace

FaultLimits readFaultLimits(const Dictionary& controlDict)
{
    FaultLimits limits;
    limits.maxSpeed = limitOrDefault(controlDict, "maxSpeed", 0.0);
    limits.maxPressureResidual =
        limitOrDefault(controlDict, "maxPressureResidual", limits.maxPressureResidual);
    limits.maxNumberDensityRatio = controlDict.getOrDefault<double>(
        "maxNumberDensityRatio", limits.maxNumberDensityRatio, atLeast(1.0));
    return limits;
}

std::optional<std::string> physicsFault(const Particles& particles, double n0, double maxSpeed)
{
    double speed = 0;
    if (!anyParticle(particles, [&](std::size_t i)
                     { double s; return tooFast(particles, i, maxSpeed, s); }))
    {
        return std::nullopt;
    }
    Ranking bad;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (tooFast(particles, i, maxSpeed, speed))
        {
            bad.emplace_back(speed, i);
        }
    }
    sortWorstFirst(bad);
    return format("%zu fluid particles are not finite or faster than maxSpeed %g m/s; the "
                  "worst:\n",
                  bad.size(), maxSpeed) +
           listWorst(particles, n0, bad, [](double) { return std::string(); }) +
           "Advice: a smaller deltaT or maxCo (controlDict), the collision model or the mixed "
           "source term (mpsSchemes), or a larger maxSpeed if such speeds are physical.";
}

std::optional<std::string> pressureSolveFault(const Particles& particles,
                                              const SolverReport& report,
                                              const PressurePoissonSystem& system,
                                              const Eigen::VectorXd& x, double n0,
                                              double maxResidual)
{
    if (report.converged && std::isfinite(report.residual))
    {
        return std::nullopt;
    }
    if (std::isfinite(report.residual) && report.residual <= maxResidual)
    {
        return std::nullopt; // a small miss: counted in the summary, not fatal
    }
    const Eigen::VectorXd residual = system.rhs() - system.matrix() * x;
    Ranking bad;
    for (Eigen::Index k = 0; k < residual.size(); ++k)
    {
        bad.emplace_back(std::abs(residual[k]), system.particleOf(static_cast<std::size_t>(k)));
    }
    sortWorstFirst(bad);
    return format("the pressure Poisson equation did not converge: relative residual %g after "
                  "%d iterations, above maxPressureResidual %g (%zu unknowns); the particles "
                  "of the largest residuals |b - A P|_i:\n",
                  report.residual, report.iterations, maxResidual, system.unknownCount()) +
           listWorst(particles, n0, bad,
                     [](double r) { return format(", residual %g Pa/m^2", r); }) +
           "Advice: a larger maxIter or another preconditioner or solver (mpsSolution); if the "
           "number densities are far from n0 the system is ill-conditioned: a smaller deltaT or "
           "maxCo (controlDict), or the mixed sourceTerm (mpsSchemes).";
}

std::optional<std::string> numberDensityFault(const Particles& particles, double n0,
                                              double maxRatio)
{
    double ratio = 0;
    if (!anyParticle(particles, [&](std::size_t i)
                     { double r; return crowded(particles, i, n0, maxRatio, r); }))
    {
        return std::nullopt;
    }
    Ranking bad;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (crowded(particles, i, n0, maxRatio, ratio))
        {
            bad.emplace_back(ratio, i);
        }
    }
    sortWorstFirst(bad);
    return format("%zu fluid particles are crowded: number density n* above "
                  "maxNumberDensityRatio %g n0 (n0 = %g); the worst:\n",
                  bad.size(), maxRatio, n0) +
           listWorst(particles, n0, bad, [](double) { return std::string(); }) +
           "Advice: a smaller deltaT or maxCo (controlDict), the mixed sourceTerm or the "
           "collision model (mpsSchemes); a larger maxNumberDensityRatio if such compression "
           "is expected.";
}

double maxNumberDensityRatio(const Particles& particles, double n0)
{
    // A maximum does not depend on the order of its terms: the same bits whatever the threads.
    return std::max(0.0, parallelMax(particles.size(), [&](std::size_t i)
                    { return particles.isFluid(i) ? particles.numberDensity[i] / n0 : 0.0; }));
}
} // namespace mps
