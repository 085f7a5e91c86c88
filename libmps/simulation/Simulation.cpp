// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulation/Simulation.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Parallel.hpp"
#include "core/wallClock.hpp"
#include "io/ParticleFile.hpp"
#include "simulation/physicsFault.hpp"
#include "simulation/RunControl.hpp"
#include "simulation/readParameters.hpp"

#include <algorithm>
#include <cmath>

namespace mps
{
Simulation::Simulation(const CaseFolder& caseFolder, std::optional<long> maxSteps)
    : case_(caseFolder), maxSteps_(maxSteps)
{
    const Dictionary controlDict = Dictionary::fromFile(case_.system("controlDict"));
    const RunControl control = readRunControl(controlDict); // every key checked now
    if (control.threads)
    {
        setThreadCount(*control.threads);
    }
    progressInterval_ = control.progressInterval;
    startTime_ = control.startTime;
    if (control.fromLatestTime)
    {
        startTime_ = case_.latestTime().value_or(startTime_);
    }
    faultLimits_ = control.faults;

    ParticleState state = readParticles(case_.particleFile(startTime_));
    particles_ = std::move(state.particles);
    // The time stored in the file, not the folder name's rounding of it: a restarted run then
    // takes exactly the steps an uninterrupted one would.
    startTime_ = state.time;
    time_ = std::make_unique<TimeControl>(controlDict, startTime_);
    step_ = makeSemiImplicitStep(case_, particles_.dimension);
    if (control.energyBudget)
    {
        step_->enableEnergyBudget();
    }
    const Vector& g = step_->parameters().g;
    domain_ = domainOf(particles_, g, step_->parameters().l0);
    const double freeFall = std::sqrt(2 * g.norm() * domain_.wallHeight);
    if (faultLimits_.maxSpeed == 0)
    {
        faultLimits_.maxSpeed = freeFall > 0 ? 10 * freeFall : 1e300;
    }
    sampler_ = std::make_unique<Sampler>(
        case_, startTime_, SamplerOptions{control.sampleEvery, true, probeDomainOf(particles_)});
    step_->updateNumberDensity(particles_);
    // The first step's dt comes from the state read, exactly as if the run had gone on.
    lastReport_.maxFluidSpeed = maxFluidSpeed(particles_);
    lastWrittenTime_ = startTime_;
    wallStart_ = wallClock();
}

bool Simulation::running() const
{
    return time_->running() && (!maxSteps_ || stepsRun_ < *maxSteps_);
}

void Simulation::advance()
{
    copyParticles(particles_, lastGood_);
    lastGoodTime_ = time_->time();
    lastDeltaT_ = time_->nextDeltaT(lastReport_.maxFluidSpeed, step_->parameters().l0);
    lastReport_ = step_->advance(particles_, lastDeltaT_, phaseTimes_);
    checkPhysics();
    if (const RemovedFluid removed = removeParticlesOutside(particles_, domain_); removed.removed)
    {
        removedParticles_ += removed.removed;
        removedOverTop_ += removed.overTop;
        // The next dt must not depend on particles that are gone (nor differ on a restart).
        lastReport_.maxFluidSpeed = maxFluidSpeed(particles_);
    }
    time_->advance(lastDeltaT_);
    ++stepsRun_;
    iterationsTotal_ += lastReport_.solver.iterations;
    if (!lastReport_.solver.converged)
    {
        ++unconvergedSolves_;
        worstResidual_ = std::max(worstResidual_, lastReport_.solver.residual);
    }
}

//- The checks of physicsFault.hpp. Every fault of the step is reported: crowding (cause) and
//  speed (effect) often come together, and the first alone would hide the other.
void Simulation::checkPhysics()
{
    const double n0 = step_->parameters().reference.n0;
    std::string faults;
    for (const auto& fault :
         {physicsFault(particles_, n0, faultLimits_.maxSpeed),
          pressureSolveFault(particles_, lastReport_.solver, step_->pressureSystem(),
                             step_->pressureSolution(), n0, faultLimits_.maxPressureResidual),
          numberDensityFault(particles_, n0, faultLimits_.maxNumberDensityRatio)})
    {
        if (fault)
        {
            faults += (faults.empty() ? "" : "\n") + *fault;
        }
    }
    if (!faults.empty())
    {
        stopOnFault(faults);
    }
    maxNumberDensityRatio_ = std::max(maxNumberDensityRatio_, maxNumberDensityRatio(particles_, n0));
}

void Simulation::stopOnFault(const std::string& fault)
{
    // Keep the last sound state, unless it is already on disk.
    if (lastGoodTime_ != lastWrittenTime_)
    {
        writeParticles(case_.particleFile(lastGoodTime_), lastGood_, lastGoodTime_);
        case_.writePvdIndex();
    }
    throw RunTimeFault(format("step %ld, time %g s (dt %g s): ", time_->step() + 1,
                              lastGoodTime_ + lastDeltaT_, lastDeltaT_) +
                       fault + "\nThe last sound state, at time " + timeName(lastGoodTime_) +
                       " s, is written.");
}

void Simulation::sample()
{
    if (sampler_->active())
    {
        const double start = wallClock();
        sampler_->sample(particles_, time_->time(), step_->parameters().l0);
        phaseTimes_.output += wallClock() - start;
    }
}

void Simulation::writeIfWriteTime()
{
    if (time_->writeTime())
    {
        write();
    }
}

void Simulation::write()
{
    if (time_->time() == lastWrittenTime_)
    {
        return;
    }
    const double start = wallClock();
    writeParticles(case_.particleFile(time_->time()), particles_, time_->time());
    case_.writePvdIndex();
    lastWrittenTime_ = time_->time();
    phaseTimes_.output += wallClock() - start;
}
} // namespace mps
