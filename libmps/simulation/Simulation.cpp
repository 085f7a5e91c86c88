// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulation/Simulation.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Parallel.hpp"
#include "core/wallClock.hpp"
#include "io/ParticleFile.hpp"
#include "simulation/physicsFault.hpp"
#include "simulation/readParameters.hpp"

#include <cmath>

namespace mps
{
Simulation::Simulation(const CaseFolder& caseFolder, std::optional<long> maxSteps)
    : case_(caseFolder), maxSteps_(maxSteps)
{
    const Dictionary controlDict = Dictionary::fromFile(case_.system("controlDict"));
    controlDict.found("application");
    if (controlDict.found("threads"))
    {
        setThreadCount(controlDict.get<int>("threads", positiveInteger()));
    }
    progressInterval_ = controlDict.getOrDefault<double>("progressInterval", 1.0, nonNegative());
    const std::string startFrom =
        controlDict.getWordOrDefault("startFrom", "startTime", {"startTime", "latestTime"});
    startTime_ = controlDict.getOrDefault<double>("startTime", 0.0, nonNegative());
    if (startFrom == "latestTime")
    {
        startTime_ = case_.latestTime().value_or(startTime_);
    }
    time_ = std::make_unique<TimeControl>(controlDict, startTime_); // checks its keys now
    //- In-run probes every N steps (sampling/Sampler.hpp); 1 samples every step.
    const long sampleEvery = controlDict.getOrDefault<int>("sampleEvery", 1, positiveInteger());
    // 0 (absent): derived from the walls' height below.
    const double maxSpeed = controlDict.getOrDefault<double>("maxSpeed", 0.0, positive());
    controlDict.checkUnknownKeys();

    ParticleState state = readParticles(case_.particleFile(startTime_));
    particles_ = std::move(state.particles);
    // The time stored in the file, not the folder name's rounding of it: a restarted run then
    // takes exactly the steps an uninterrupted one would.
    startTime_ = state.time;
    time_ = std::make_unique<TimeControl>(controlDict, startTime_);
    step_ = makeSemiImplicitStep(case_, particles_.dimension);
    const Vector& g = step_->parameters().g;
    domain_ = domainOf(particles_, g);
    const double freeFall = std::sqrt(2 * g.norm() * domain_.wallHeight);
    maxSpeed_ = maxSpeed > 0 ? maxSpeed : freeFall > 0 ? 10 * freeFall : 1e300;
    sampler_ = std::make_unique<Sampler>(case_, startTime_, SamplerOptions{sampleEvery});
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
    lastGood_ = particles_;
    lastGoodTime_ = time_->time();
    lastDeltaT_ = time_->nextDeltaT(lastReport_.maxFluidSpeed, step_->parameters().l0);
    lastReport_ = step_->advance(particles_, lastDeltaT_, phaseTimes_);
    if (const auto fault = physicsFault(particles_, maxSpeed_))
    {
        stopOnFault(*fault);
    }
    if (const std::size_t removed = removeParticlesOutside(particles_, domain_))
    {
        removedParticles_ += removed;
        // The next dt must not depend on particles that are gone (nor differ on a restart).
        lastReport_.maxFluidSpeed = maxFluidSpeed(particles_);
    }
    time_->advance(lastDeltaT_);
    ++stepsRun_;
    iterationsTotal_ += lastReport_.solver.iterations;
    if (!lastReport_.solver.converged)
    {
        ++unconvergedSolves_;
    }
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
