// SPDX-License-Identifier: GPL-3.0-or-later
#include "scheme/SemiImplicitStep.hpp"

#include "boundary/collision.hpp"
#include "core/Parallel.hpp"
#include "core/wallClock.hpp"
#include "operators/numberDensity.hpp"
#include "particles/fluidEnergy.hpp"
#include "scheme/particleShifting.hpp"


namespace mps
{
namespace
{
//- Adds the wall time since start to phase and restarts the clock.
void lap(double& phase, double& start)
{
    const double now = wallClock();
    phase += now - start;
    start = now;
}
} // namespace

SemiImplicitStep::SemiImplicitStep(MpsParameters parameters, SchemeSettings schemes,
                                   std::unique_ptr<PressureSolver> solver)
    : parameters_(std::move(parameters)), schemes_(std::move(schemes)), solver_(std::move(solver))
{
}

StepReport SemiImplicitStep::advance(Particles& particles, Scalar dt, PhaseTimes& times)
{
    double start = wallClock();
    sortByCell(particles);
    if (viscousAtStart())
    {
        findNeighbours(particles, isFluid_); // the viscous term's pairs at r^n
    }
    // The energy budget (energyBudget.hpp): each stage's change of the fluid's energy.
    Scalar energy = 0, pressureCycle = 0, shifting = 0;
    if (energyBudget_)
    {
        energy = fluidEnergy(particles, parameters_.rho, parameters_.g, parameters_.l0).total();
    }
    lap(times.neighbours, start);

    predict(particles, dt); // step 1
    pressureCycle += account(particles, &EnergyBudget::predict, energy);
    lap(times.explicitPart, start);

    cells_.build(particles.position, parameters_.largestRadius(), parameters_.dimension);
    markActiveRows(particles);
    findNeighbours(particles, isActive_);
    if (viscousAtPredicted())
    {
        lap(times.neighbours, start);
        addViscousTerm(particles, dt); // step 1's u*, on the pairs at r*
        pressureCycle += account(particles, &EnergyBudget::predict, energy);
        lap(times.explicitPart, start);
    }
    if (schemes_.collision.enabled)
    {
        collide(particles, neighbours_, schemes_.collision, parameters_.l0, dt, velocityWork_,
                movedByCollision_);
        neighbours_.updateDistances(particles.position, movedByCollision_);
        pressureCycle += account(particles, &EnergyBudget::collision, energy);
    }
    if (separateNear())
    {
        nearNeighbours_.keepWithin(neighbours_, nearRadius()); // after the collision's moves
    }
    lap(times.neighbours, start);

    numberDensity(nearNeighbours(), parameters_.reNumberDensity, isActive_,
                  particles.numberDensity); // step 2
    StepReport report = solvePressure(particles, dt, times); // steps 3 and 4
    start = wallClock();

    correct(particles, dt); // step 5
    pressureCycle += account(particles, &EnergyBudget::correction, energy);
    if (schemes_.shifting.enabled)
    {
        shift(particles, dt);
        shifting = account(particles, &EnergyBudget::shifting, energy);
    }
    if (energyBudget_)
    {
        countRises(pressureCycle, shifting);
    }
    report.maxFluidSpeed = maxFluidSpeed(particles);
    lap(times.correction, start);
    return report;
}

Scalar SemiImplicitStep::account(const Particles& particles, Scalar EnergyBudget::*stage,
                                 Scalar& energy)
{
    if (!energyBudget_)
    {
        return 0;
    }
    const Scalar now = fluidEnergy(particles, parameters_.rho, parameters_.g, parameters_.l0).total();
    const Scalar change = now - energy;
    (*energyBudget_).*stage += change;
    energy = now;
    return change;
}

void SemiImplicitStep::countRises(Scalar pressureCycle, Scalar shifting)
{
    EnergyBudget& b = *energyBudget_;
    const auto tally = [](Scalar change, long& steps, Scalar& rise)
    {
        if (change > 0)
        {
            ++steps;
            rise += change;
        }
    };
    tally(pressureCycle + shifting, b.risingSteps, b.rise);
    tally(pressureCycle, b.pressureCycleRisingSteps, b.pressureCycleRise);
    tally(shifting, b.shiftingRisingSteps, b.shiftingRise);
}

void SemiImplicitStep::sortByCell(Particles& particles)
{
    cells_.build(particles.position, parameters_.largestRadius(), parameters_.dimension);
    particles.permute(std::span<const std::uint32_t>(cells_.order()));
    cells_.adoptCellOrder();

    const std::size_t n = particles.size();
    isFluid_.resize(n);
    isFluidOrWall_.resize(n);
    parallelFor(n, [&](std::size_t i)
    {
        isFluid_[i] = particles.type[i] == ParticleType::fluid;
        isFluidOrWall_[i] = particles.type[i] != ParticleType::dummy;
    });
}

//- Fluid particles, and the wall particles that have fluid within reach: only these need a
//  neighbour list, a number density and possibly a pressure unknown. A wall particle with no
//  fluid in the cells around it has no fluid within any interaction radius; it leaves its
//  number density unset (0) and is a Dirichlet (P = 0) neighbour, as it would be on the free surface
//  anyway (walls and dummies alone fill at most half of its neighbourhood).
void SemiImplicitStep::markActiveRows(Particles& particles)
{
    cells_.markCells(isFluid_);
    isActive_.resize(particles.size());
    parallelFor(particles.size(), [&](std::size_t i)
    {
        isActive_[i] = isFluid_[i] || (particles.type[i] == ParticleType::wall &&
                                       cells_.markedAround(particles.position[i]));
        if (!isActive_[i] && particles.type[i] == ParticleType::wall)
        {
            // Not computed: 0 says so in the output, and keeps a restarted run's state the
            // same as an uninterrupted one's.
            particles.numberDensity[i] = 0;
        }
    });
}

//- Particle shifting of the fluid particles inside the fluid, from the positions r^{n+1} (the
//  pairs found at r* are kept; their distances are brought up to date).
void SemiImplicitStep::shift(Particles& particles, Scalar dt)
{
    neighbours_.updateDistances(particles.position);
    isShifted_.resize(particles.size());
    parallelFor(particles.size(), [&](std::size_t i)
                { isShifted_[i] = isFluid_[i] && !isSurface_[i]; });
    shiftParticles(particles, neighbours_, isShifted_, isSurface_, schemes_.shifting,
                   parameters_, dt, velocityWork_);
}

void SemiImplicitStep::findNeighbours(const Particles& particles, const std::vector<char>& rows)
{
    neighbours_.build(particles.position, cells_, parameters_.largestRadius(), rows);
}

void SemiImplicitStep::updateNumberDensity(Particles& particles)
{
    sortByCell(particles);
    findNeighbours(particles, isFluidOrWall_);
    numberDensity(neighbours_, parameters_.reNumberDensity, isFluidOrWall_,
                  particles.numberDensity);
}
} // namespace mps
