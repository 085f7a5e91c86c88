// SPDX-License-Identifier: GPL-3.0-or-later
//- What mpsFoam prints: the header before the time loop, the progress lines, the summary.
#include "core/Log.hpp"
#include "core/Parallel.hpp"
#include "core/wallClock.hpp"
#include "simulation/Simulation.hpp"

#include <cstdlib>


namespace mps
{
namespace
{

std::string clockText(double seconds)
{
    const long s = static_cast<long>(seconds + 0.5);
    return format("%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
}
} // namespace

std::string Simulation::header() const
{
    const auto counts = particles_.countByType();
    const MpsParameters& p = step_->parameters();
    std::string text;
    text += format("Case        %s\n", case_.root().c_str());
    text += format("Particles   %zu (fluid %zu, wall %zu, dummy %zu), %dD\n", particles_.size(),
                   counts[0], counts[1], counts[2], p.dimension);
    text += format("Spacing     l0 = %g m\n", p.l0);
    text += format("Reference   n0 = %.6g, n0 (gradient) = %.6g, n0 (Laplacian) = %.6g, "
                   "lambda = %.6g l0^2\n",
                   p.reference.n0, p.reference.n0Gradient, p.reference.n0Laplacian,
                   p.reference.lambda / (p.l0 * p.l0));
    text += format("Fluid       rho = %g kg/m^3, nu = %g m^2/s, g = (%g %g %g) m/s^2\n", p.rho,
                   p.nu, p.g[0], p.g[1], p.g[2]);
    text += "Schemes\n" + step_->schemes().summary();
    text += "Pressure    " + step_->solver().description() + "\n";
    if (time_->maxCo())
    {
        text += format("Time        %g to %g s, adaptive dt: maxCo %g, deltaT <= %g s, "
                       "write every %g s\n",
                       time_->time(), time_->endTime(), *time_->maxCo(), time_->deltaT(),
                       time_->writeInterval());
    }
    else
    {
        text += format("Time        %g to %g s, fixed dt %g s, write every %g s\n",
                       time_->time(), time_->endTime(), time_->deltaT(), time_->writeInterval());
    }
    text += "Domain      " + domain_.describe() +
            format(" (fluid leaving it is removed)\n");
    text += format("Faults      stop at speed > %g m/s, PPE residual > %g, n*/n0 > %g\n",
                   faultLimits_.maxSpeed, faultLimits_.maxPressureResidual,
                   faultLimits_.maxNumberDensityRatio);
    // How waiting threads wait changes the speed on 2 threads by up to 8x: say what is in force.
    const char* policy = std::getenv("OMP_WAIT_POLICY");
    const char* spin = std::getenv("GOMP_SPINCOUNT");
    text += format("Threads     %d (OMP_WAIT_POLICY %s, GOMP_SPINCOUNT %s)\n", threadCount(),
                   policy ? policy : "unset", spin ? spin : "unset");
    return text;
}

std::string Simulation::progressLine(bool force)
{
    const double now = wallClock();
    if (!force && now - lastProgress_ < progressInterval_)
    {
        return {};
    }
    lastProgress_ = now;
    const double elapsed = now - wallStart_;
    const double done = time_->time() - startTime_;
    const double eta = done > 0 ? elapsed * (time_->endTime() - time_->time()) / done : 0.0;
    const double courant = lastReport_.maxFluidSpeed * lastDeltaT_ / step_->parameters().l0;
    std::string line =
        format("Step %7ld  Time = %.5f s  dt = %.3e  Co = %.3f  PPE iters = %4d  "
               "residual = %.2e  surface = %6zu  Clock = %s  ETA = %s",
               time_->step(), time_->time(), lastDeltaT_, courant, lastReport_.solver.iterations,
               lastReport_.solver.residual, lastReport_.surfaceParticles,
               clockText(elapsed).c_str(), clockText(eta).c_str());
    if (removedParticles_ > 0)
    {
        line += format("  removed = %zu (%zu over the top)", removedParticles_, removedOverTop_);
    }
    return line + "\n";
}

std::string Simulation::summary() const
{
    const double wall = wallClock() - wallStart_;
    const double simulated = time_->time() - startTime_;
    const PhaseTimes& t = phaseTimes_;
    const double total = std::max(t.total(), 1e-12);
    std::string text;
    text += format("Steps       %ld (time %g to %g s)\n", stepsRun_, startTime_, time_->time());
    text += format("Wall time   %.2f s (%.1f wall s per simulated s)\n", wall,
                   simulated > 0 ? wall / simulated : 0.0);
    text += format("Throughput  %.3g particle-steps/s (%zu particles)\n",
                   wall > 0 ? double(particles_.size()) * stepsRun_ / wall : 0.0,
                   particles_.size());
    text += format("Removed     %zu fluid particles that left the domain: %zu over the walls' top, "
                   "%zu through a wall or the floor (%zu fluid remain)\n",
                   removedParticles_, removedOverTop_, removedParticles_ - removedOverTop_,
                   particles_.countByType()[0]);
    text += format("PPE         %.1f iterations per step, %ld solves not converged",
                   stepsRun_ > 0 ? iterationsTotal_ / stepsRun_ : 0.0, unconvergedSolves_);
    text += unconvergedSolves_ > 0 ? format(" (worst residual %.3g)\n", worstResidual_)
                                   : std::string("\n");
    if (const std::string solver = step_->solver().summary(); !solver.empty())
    {
        text += "            " + solver + "\n";
    }
    text += format("Density     largest fluid n*/n0 %.4g\n", maxNumberDensityRatio_);
    text += format("Phases      neighbours %.1f%%  explicit %.1f%%  PPE assembly %.1f%%  "
                   "PPE solve %.1f%%  correction %.1f%%  output %.1f%%\n",
                   100 * t.neighbours / total, 100 * t.explicitPart / total,
                   100 * t.assembly / total, 100 * t.solve / total, 100 * t.correction / total,
                   100 * t.output / total);
    if (const auto& budget = step_->energyBudget())
    {
        text += format("Energy      change by stage, J%s: predict %+.4g  collision %+.4g  "
                       "correction %+.4g  shifting %+.4g  (all %+.4g)\n"
                       "            it rose in %ld of %ld steps, by %.4g in all; predict, "
                       "collision and correction together raised it in %ld steps, by %.4g; "
                       "shifting in %ld, by %.4g\n",
                       particles_.dimension == 2 ? "/m" : "", budget->predict, budget->collision,
                       budget->correction, budget->shifting, budget->total(),
                       budget->risingSteps, stepsRun_, budget->rise,
                       budget->pressureCycleRisingSteps, budget->pressureCycleRise,
                       budget->shiftingRisingSteps, budget->shiftingRise);
    }
    return text;
}
} // namespace mps
