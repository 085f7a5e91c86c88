// SPDX-License-Identifier: GPL-3.0-or-later
//- Where step 1 takes the viscous term (scheme/viscousTerm.hpp), on one step of a fluid pair in
//  the middle of the still tank's walls (StillTankCase.hpp, l0 = 0.01 m, dt = 1e-3 s, re_lap
//  2.1 l0). The two particles close in on each other at 0.75 m/s along x, from 2.15 l0 apart
//  (out of reach) to 2.0 l0 at r* (in reach). Alone, they are free surface (n* far below beta n0),
//  so P = 0 and nothing but viscosity and gravity changes their velocity (XMPS off; no collision
//  at 2 l0, no shifting on the surface):
//  - atStart takes lap u^n at r^n, where the pair is out of reach: u^{n+1} = u^n + dt g;
//  - atPredicted takes it at r*: u^{n+1} = u^n + dt (g + nu 2d/(lambda n0) (u_j - u_i) w(r*));
//  - with nu = 0 either leaves u^n + dt g (atPredicted too, with the pair in reach at r*).
//  The tutorial's eddy viscosity (subParticleScale) is taken out: these are the molecular term's,
//  but for the last test, which keeps it: the pair's nu_t is Smagorinsky's of its strain rate at
//  r*, written to particles.vtu, and the pair exchanges momentum with nu + nu_t.
#include "StillTankCase.hpp"

#include "io/ParticleFile.hpp"
#include "kernel/ReferenceValues.hpp"
#include "kernel/weight.hpp"

#include <algorithm>
#include <cmath>

namespace
{
constexpr double l0 = 0.01;
constexpr double dt = 1e-3;
constexpr double viscous = 1e-3; // nu, large, so that its change stands far above rounding
constexpr double speed = 0.75;
const mps::Vector g(0, 0, -9.8);

struct PairRun
{
    mps::Vector velocity[2]; // after the step, by id of the pair
    mps::Vector start[2];    // the pair's positions before it
    double eddyViscosity[2] = {-1, -1}; // nu_t in particles.vtu, by id of the pair
    double wallEddyViscosity = -1;      // the largest over wall and dummy particles
};

PairRun runPair(const std::string& viscousTerm, double nu = viscous,
                bool subParticleScale = false)
{
    mps::test::CaseFixture tank("damBreak");
    mps::test::makeStillTank(tank, "1.0e-3");
    tank.write("constant/transportProperties", "rho: 1000\nnu: " + std::to_string(nu) + "\n");
    std::string schemes = tank.read("system/mpsSchemes");
    schemes = std::regex_replace(schemes, std::regex("type: distribution"), "type: numberDensity");
    // The molecular viscous term alone: no eddy viscosity (scheme/subParticleScale.hpp).
    schemes = std::regex_replace(schemes, std::regex("\nsubParticleScale:\n(    [^\n]*\n)+"),
                                 subParticleScale ? "\nsubParticleScale: {smagorinskyConstant: "
                                                    "0.12}\n"
                                                  : "\n");
    tank.write("system/mpsSchemes", schemes);
    tank.set("system/mpsSchemes", "viscousTerm", viscousTerm); // the tutorial has the key
    tank.set("system/mpsSchemes", "xmpsEpsilon", "0");

    const mps::Particles generated = tank.generate();
    mps::Particles pair;
    for (std::size_t i = 0; i < generated.size(); ++i)
    {
        if (!generated.isFluid(i))
        {
            pair.add(generated.position[i], generated.type[i]);
        }
    }
    const std::size_t first = pair.size();
    PairRun run;
    for (int k = 0; k < 2; ++k)
    {
        const double side = k == 0 ? -1 : 1;
        run.start[k] = mps::Vector(0.05 + side * 1.075 * l0, 0.05, 0.05);
        pair.add(run.start[k], mps::ParticleType::fluid);
        pair.velocity.back() = mps::Vector(-side * speed, 0, 0);
    }
    mps::writeParticles(tank.root() / "0/particles.vtu", pair, 0.0);

    const mps::Particles final = tank.run();
    const bool hasEddyViscosity = final.eddyViscosity.size() == final.size();
    EXPECT_EQ(hasEddyViscosity, subParticleScale) << "particles.vtu's eddyViscosity array";
    for (std::size_t i = 0; i < final.size(); ++i)
    {
        const double nuT = hasEddyViscosity ? final.eddyViscosity[i] : -1;
        if (final.isFluid(i))
        {
            const auto k = final.id[i] - static_cast<mps::Label>(first);
            run.velocity[k] = final.velocity[i];
            run.eddyViscosity[k] = nuT;
        }
        else
        {
            run.wallEddyViscosity = std::max(run.wallEddyViscosity, nuT);
        }
    }
    return run;
}

//- The pair's velocities after the step are u^n + dt g: no viscous exchange.
void expectGravityAlone(const PairRun& run)
{
    for (int k = 0; k < 2; ++k)
    {
        const mps::Vector expected = mps::Vector((k == 0 ? 1 : -1) * speed, 0, 0) + dt * g;
        EXPECT_NEAR((run.velocity[k] - expected).norm(), 0.0, 1e-15) << "particle " << k;
    }
}

TEST(ViscousTerm, atStartTakesThePairsAtTheStartOfTheStep)
{
    expectGravityAlone(runPair("atStart"));
}

TEST(ViscousTerm, withoutViscosityNeitherChoiceExchangesMomentum)
{
    expectGravityAlone(runPair("atStart", 0.0));
    expectGravityAlone(runPair("atPredicted", 0.0));
}

TEST(ViscousTerm, atPredictedTakesThePairsAtThePredictedPositions)
{
    const PairRun run = runPair("atPredicted");
    const mps::Vector u[2] = {mps::Vector(speed, 0, 0), mps::Vector(-speed, 0, 0)};
    const double reLap = 2.1 * l0;
    const mps::ReferenceValues reference = mps::referenceValues(3, l0, reLap, reLap, reLap);
    const double factor = 2.0 * 3 / (reference.lambda * reference.n0Laplacian);
    const double rStar = ((run.start[1] + dt * (u[1] + dt * g)) -
                          (run.start[0] + dt * (u[0] + dt * g))).norm();
    ASSERT_NEAR(rStar, 2.0 * l0, 1e-12);
    for (int k = 0; k < 2; ++k)
    {
        const mps::Vector change =
            viscous * factor * (u[1 - k] - u[k]) * mps::weight(rStar, reLap);
        const mps::Vector expected = u[k] + dt * (g + change);
        // Rounding of velocities near 1 m/s: well below 1e-13. The viscous change itself must
        // stand far above that, or the check would not tell the two choices apart.
        constexpr double tolerance = 1e-13;
        EXPECT_NEAR((run.velocity[k] - expected).norm(), 0.0, tolerance) << "particle " << k;
        EXPECT_GT((dt * change).norm(), 1e6 * tolerance);
    }
}

TEST(ViscousTerm, theEddyViscosityOfThePairIsWrittenAndTaken)
{
    // At r* the pair, 2 l0 apart along x, closes at du = 1.5 m/s: each one's velocity gradient
    // has the one component D_xx = (d/n0_grad) du w(r*) / r*, so |S| = sqrt(2) |D_xx| and
    // nu_t = (Cs l0)^2 |S| for both (the walls are out of reach, their nu_t 0). The exchange
    // then goes with nu_ij = nu + nu_t.
    const PairRun run = runPair("atPredicted", viscous, true);
    const mps::Vector u[2] = {mps::Vector(speed, 0, 0), mps::Vector(-speed, 0, 0)};
    const double re = 2.1 * l0; // the tutorial's radii: 2.1 l0 for all three
    const mps::ReferenceValues reference = mps::referenceValues(3, l0, re, re, re);
    const double rStar = ((run.start[1] + dt * (u[1] + dt * g)) -
                          (run.start[0] + dt * (u[0] + dt * g))).norm();
    const double strainRate = std::sqrt(2.0) * 3 / reference.n0Gradient * 2 * speed *
                              mps::weight(rStar, re) / rStar;
    const double nuT = std::pow(0.12 * l0, 2) * strainRate;
    const double factor = 2.0 * 3 / (reference.lambda * reference.n0Laplacian);
    EXPECT_EQ(run.wallEddyViscosity, 0.0);
    for (int k = 0; k < 2; ++k)
    {
        EXPECT_NEAR(run.eddyViscosity[k], nuT, 1e-12 * nuT) << "particle " << k;
        const mps::Vector change =
            (viscous + nuT) * factor * (u[1 - k] - u[k]) * mps::weight(rStar, re);
        EXPECT_NEAR((run.velocity[k] - (u[k] + dt * (g + change))).norm(), 0.0, 1e-13)
            << "particle " << k;
    }
    // nu_t must move the velocity well past the check's tolerance, or it would not show.
    EXPECT_GT(dt * nuT * factor * 2 * speed * mps::weight(rStar, re), 1e4 * 1e-13);
}
} // namespace
