// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A run of mpsFoam on a case folder: reads system/controlDict, system/mpsSchemes,
//  system/mpsSolution, constant/transportProperties and constant/g (every key checked before
//  any work), the particles of the start time (0, or the latest written time with
//  `startFrom: latestTime`), then advances, samples, writes and reports.
#include "io/CaseFolder.hpp"
#include "particles/Particles.hpp"
#include "sampling/Sampler.hpp"
#include "simulation/Domain.hpp"
#include "simulation/physicsFault.hpp"
#include "scheme/SemiImplicitStep.hpp"
#include "time/TimeControl.hpp"

#include <memory>
#include <optional>
#include <string>

namespace mps
{
class Simulation
{
public:
    explicit Simulation(const CaseFolder& caseFolder, std::optional<long> maxSteps = {});

    //- False once endTime (or the -steps limit) is reached.
    bool running() const;
    void advance();
    void sample();
    void writeIfWriteTime();
    //- Writes the present state whatever the time (used on stop requests and at the end).
    void write();

    //- The header: particles by type, n0, lambda, schemes, solver, threads.
    std::string header() const;
    //- A progress line, or an empty string when the last one was printed too recently.
    std::string progressLine(bool force = false);
    std::string summary() const;

    const TimeControl& time() const { return *time_; }
    //- The energy change of each stage so far, with controlDict's `energyBudget: on`.
    const std::optional<EnergyBudget>& energyBudget() const { return step_->energyBudget(); }
    const Particles& particles() const { return particles_; }

private:
    void checkPhysics();
    [[noreturn]] void stopOnFault(const std::string& fault);

    CaseFolder case_;
    std::optional<long> maxSteps_;
    Particles particles_;
    std::unique_ptr<TimeControl> time_;
    std::unique_ptr<SemiImplicitStep> step_;
    std::unique_ptr<Sampler> sampler_;
    Domain domain_;
    FaultLimits faultLimits_;
    std::size_t removedParticles_ = 0;
    std::size_t removedOverTop_ = 0; // of them, over the walls' open top (Domain.hpp)
    Particles lastGood_; // the state before the present step, written if the step goes wrong
    double lastGoodTime_ = 0;
    PhaseTimes phaseTimes_;
    StepReport lastReport_;
    double startTime_ = 0;
    double wallStart_ = 0;
    double lastProgress_ = -1e300;
    double progressInterval_ = 1.0;
    double lastDeltaT_ = 0;
    double lastWrittenTime_ = -1;
    long stepsRun_ = 0;
    long unconvergedSolves_ = 0;
    double iterationsTotal_ = 0;
    double worstResidual_ = 0;         // of the solves that missed their tolerance
    double maxNumberDensityRatio_ = 0; // the largest fluid n*/n0 of the run
};
} // namespace mps
