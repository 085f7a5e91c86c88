// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  One semi-implicit MPS time step (SPEC section 3; Zhang & Wan 2011 section 2.2):
//    1. predict      u* = u^n + dt (nu lap u^n + g),  r* = r^n + dt u*        (fluid only)
//                    (lap at r^n, or at r* on the pressure's pairs: viscousTerm.hpp)
//    2. number density n* at r*
//    3. free surface  n* < beta n0  ->  P = 0
//    4. pressure      A P^{n+1} = b, A = -<lap>, b from the source term
//    5. correct       u^{n+1} = u* - dt/rho <grad P^{n+1}>  (+ XMPS smoothing, eqs. 26-28)
//                     r^{n+1} = r^n + dt u^{n+1}
//    (optional) particle shifting of r^{n+1} (particleShifting.hpp)
//  Wall and dummy particles stay fixed with zero velocity (no-slip in the viscous term).
//  Particles are reordered by neighbour cell at the start of each step.
#include "neighbour/CellList.hpp"
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "particles/Particles.hpp"
#include "pressure/PressurePoissonSystem.hpp"
#include "pressure/PressureSolver.hpp"
#include "scheme/SchemeSettings.hpp"
#include "scheme/energyBudget.hpp"

#include <algorithm>
#include <memory>
#include <optional>

namespace mps
{
//- Wall-clock seconds spent per phase, accumulated over steps.
struct PhaseTimes
{
    double neighbours = 0;
    double explicitPart = 0;
    double assembly = 0;
    double solve = 0;
    double correction = 0;
    double output = 0;
    double total() const
    {
        return neighbours + explicitPart + assembly + solve + correction + output;
    }
};

struct StepReport
{
    SolverReport solver;
    std::size_t unknowns = 0;
    std::size_t surfaceParticles = 0;
    std::size_t groundedGroups = 0;
    Scalar maxFluidSpeed = 0; // after the step
};

class SemiImplicitStep
{
public:
    SemiImplicitStep(MpsParameters parameters, SchemeSettings schemes,
                     std::unique_ptr<PressureSolver> solver);

    StepReport advance(Particles& particles, Scalar dt, PhaseTimes& times);

    //- Number density of every fluid and wall particle at the current positions (for the first
    //  output and for restarts).
    void updateNumberDensity(Particles& particles);

    const MpsParameters& parameters() const { return parameters_; }
    const SchemeSettings& schemes() const { return schemes_; }
    const PressureSolver& solver() const { return *solver_; }
    //- The last step's pressure system and its solution (before any clipping), for the fault
    //  check of an unconverged solve (simulation/physicsFault.hpp).
    const PressurePoissonSystem& pressureSystem() const { return system_; }
    //- From now on, account each stage's change of the fluid's energy (energyBudget.hpp).
    void enableEnergyBudget() { energyBudget_.emplace(); }
    const std::optional<EnergyBudget>& energyBudget() const { return energyBudget_; }
    const Eigen::VectorXd& pressureSolution() const { return pressureUnknowns_; }

private:
    void sortByCell(Particles& particles);
    void markActiveRows(Particles& particles);
    void findNeighbours(const Particles& particles, const std::vector<char>& rows);
    void predict(Particles& particles, Scalar dt);
    void addViscousTerm(Particles& particles, Scalar dt); // viscousTerm atPredicted
    Vector temporaryVelocity(const Particles& particles, std::size_t i, Scalar dt,
                             bool viscous) const;
    //- A viscous term at all: nu > 0, or the eddy viscosity of subParticleScale.hpp.
    bool viscous() const { return parameters_.nu > 0 || schemes_.subParticleScale.enabled; }
    bool viscousAtStart() const
    {
        return viscous() && schemes_.viscousTerm == ViscousTerm::atStart;
    }
    bool viscousAtPredicted() const
    {
        return viscous() && schemes_.viscousTerm == ViscousTerm::atPredicted;
    }
    //- subParticleScale: nu_t of every fluid particle over neighbours_, before the viscous term.
    void updateEddyViscosity(Particles& particles);
    std::size_t detectSurface(const Particles& particles);
    StepReport solvePressure(Particles& particles, Scalar dt, PhaseTimes& times);
    void correct(Particles& particles, Scalar dt);
    void smoothVelocity(Particles& particles, Scalar dt); // XMPS
    void shift(Particles& particles, Scalar dt); // particle shifting, after step 5
    //- With the energy budget on: adds the fluid's energy change since `energy` to stage, sets
    //  energy to the present value and returns the change (0 with the budget off).
    Scalar account(const Particles& particles, Scalar EnergyBudget::*stage, Scalar& energy);
    //- With the energy budget on, after a step: counts whether the step, its pressure cycle
    //  (predict, collision, correction) and its shifting raised the energy.
    void countRises(Scalar pressureCycle, Scalar shifting);

    MpsParameters parameters_;
    SchemeSettings schemes_;
    std::unique_ptr<PressureSolver> solver_;

    //- The list for operators whose radius is at most max(re_n, re_grad): neighbours_ itself
    //  when that is the largest radius (the tutorials: 2.1 for all), else nearNeighbours_,
    //  its pairs within that radius (the paper's re_lap 4.0: a seventh of the pairs).
    const NeighbourList& nearNeighbours() const
    {
        return separateNear() ? nearNeighbours_ : neighbours_;
    }
    bool separateNear() const { return nearRadius() < parameters_.largestRadius(); }
    Scalar nearRadius() const
    {
        return std::max(parameters_.reNumberDensity, parameters_.reGradient);
    }

    CellList cells_;
    NeighbourList neighbours_; // to the largest radius
    NeighbourList nearNeighbours_;
    NearestWallPressure nearestWallPressure_; // dummyPressure: nearestWall
    PressurePoissonSystem system_;
    // Work arrays, sized once and reused every step.
    std::vector<char> isFluid_;
    std::vector<char> isFluidOrWall_;
    std::vector<char> isActive_; // fluid, and walls with fluid in reach: the rows of a step
    std::vector<char> isSurface_;
    std::vector<char> isUnknown_;
    std::vector<char> isShifted_;
    std::vector<Scalar> source_;
    std::vector<Vector> positionOld_;
    std::vector<Vector> velocityWork_;
    std::vector<char> movedByCollision_; // which fluid particles a collision moved this step
    Eigen::VectorXd pressureUnknowns_;
    std::vector<Label> unknownIds_; // particle id of each unknown, for solvers that keep state
    std::optional<EnergyBudget> energyBudget_;
};
} // namespace mps
