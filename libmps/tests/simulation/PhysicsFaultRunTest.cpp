// SPDX-License-Identifier: GPL-3.0-or-later
//- The physics faults stop a real run: each is triggered on a small constructed case (the dam
//  break at L/5, 250 fluid particles) and must throw a RunTimeFault whose message lists the
//  worst particles (id, position, values) and advice, with the last sound state on disk and
//  nothing else written.
#include "CaseFixture.hpp"

#include "core/Error.hpp"

#include <cstdlib>
#include <iostream>

namespace mps::test
{
namespace
{
constexpr double l0 = 0.0292; // L/5

//- The dam break at L/5 with a fixed dt and no write before endTime.
void coarseDamBreak(CaseFixture& fixture)
{
    fixture.set("system/particleGenDict", "spacing", std::to_string(l0));
    fixture.write("system/controlDict", "endTime: 0.02\ndeltaT: 1.0e-3\nwriteInterval: 1\n"
                                        "progressInterval: 1000\n");
}

//- The message of the RunTimeFault the run throws (fails when it throws nothing).
std::string faultOf(const CaseFixture& fixture, std::vector<Particles>* states = nullptr)
{
    try
    {
        fixture.runWith(
            [&](const Simulation& s)
            {
                if (states)
                {
                    states->push_back(s.particles());
                }
            });
    }
    catch (const RunTimeFault& fault)
    {
        if (std::getenv("MPS_TEST_VERBOSE"))
        {
            std::cout << fault.what() << '\n';
        }
        return fault.what();
    }
    ADD_FAILURE() << "the run ended without a fault";
    return {};
}

std::vector<std::string> timeFolders(const std::filesystem::path& root)
{
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(root))
    {
        const std::string name = entry.path().filename().string();
        if (entry.is_directory() && std::isdigit(static_cast<unsigned char>(name[0])))
        {
            names.push_back(name);
        }
    }
    return names;
}

void expectMentions(const std::string& text, const std::vector<std::string>& parts)
{
    for (const auto& part : parts)
    {
        EXPECT_NE(text.find(part), std::string::npos) << "no '" << part << "' in:\n" << text;
    }
}
} // namespace

TEST(PhysicsFaultRun, unconvergedPressureSolveStopsTheRun)
{
    CaseFixture fixture("damBreak");
    coarseDamBreak(fixture);
    // One CG iteration cannot reach 1e-12 from P = 0: the residual stays near 1.
    fixture.write("system/mpsSolution", "pressure:\n    solver: PCG\n    tolerance: 1.0e-12\n"
                                        "    maxIter: 1\n");
    fixture.generate();
    const std::string fault = faultOf(fixture);
    expectMentions(fault, {"step 1,", "the pressure Poisson equation did not converge",
                           "after 1 iterations", "maxPressureResidual 0.001", "id ",
                           "residual ", "Pa/m^2", "Advice: a larger maxIter",
                           "a smaller deltaT or maxCo", "sourceTerm", "time 0 s, is written"});
    EXPECT_EQ(timeFolders(fixture.root()), std::vector<std::string>{"0"});
}

TEST(PhysicsFaultRun, smallMissOfTheToleranceOnlyCounts)
{
    CaseFixture fixture("damBreak");
    coarseDamBreak(fixture);
    fixture.write("system/mpsSolution", "pressure:\n    solver: PCG\n    tolerance: 1.0e-12\n"
                                        "    maxIter: 1\n");
    fixture.set("system/controlDict", "endTime", "0.003");
    fixture.write("system/controlDict",
                  fixture.read("system/controlDict") + "maxPressureResidual: 0.99\n");
    fixture.generate();
    EXPECT_NO_THROW(fixture.run());
}

TEST(PhysicsFaultRun, compressedFluidStopsTheRun)
{
    CaseFixture fixture("damBreak");
    coarseDamBreak(fixture);
    Particles particles = fixture.generate();
    // Squeeze the column to 0.6 of its size about its centre: neighbours at 0.6 l0 weigh
    // 2.1/0.6 - 1 = 2.5 instead of 1.1, so n reaches several n0.
    const Vector centre(0.073, 0.073, 0.146);
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.isFluid(i))
        {
            particles.position[i] = centre + 0.6 * (particles.position[i] - centre);
        }
    }
    writeParticles(fixture.root() / "0/particles.vtu", particles, 0.0);
    const std::string fault = faultOf(fixture);
    expectMentions(fault, {"step 1,", "fluid particles are crowded",
                           "maxNumberDensityRatio 2 n0", "id ", "number density ", "n*/n0 = ",
                           "Advice: a smaller deltaT or maxCo", "sourceTerm",
                           "time 0 s, is written"});
    EXPECT_EQ(timeFolders(fixture.root()), std::vector<std::string>{"0"});
}

TEST(PhysicsFaultRun, aLaterFaultWritesTheLastSoundState)
{
    CaseFixture fixture("damBreak");
    coarseDamBreak(fixture);
    // The collapsing column passes 0.05 m/s after a few steps of 1 ms.
    fixture.write("system/controlDict", fixture.read("system/controlDict") + "maxSpeed: 0.05\n");
    fixture.generate();
    std::vector<Particles> states;
    const std::string fault = faultOf(fixture, &states);
    ASSERT_GE(states.size(), 2u) << fault;
    const double lastGoodTime = 1.0e-3 * static_cast<double>(states.size());
    expectMentions(fault, {"faster than maxSpeed 0.05", "Advice"});
    const auto folders = timeFolders(fixture.root());
    ASSERT_EQ(folders.size(), 2u) << fault;
    const ParticleState written = readParticles(CaseFolder(fixture.root()).particleFile(lastGoodTime));
    EXPECT_NEAR(written.time, lastGoodTime, 1e-12);
    const Particles& last = states.back();
    ASSERT_EQ(written.particles.size(), last.size());
    for (std::size_t i = 0; i < last.size(); ++i)
    {
        ASSERT_EQ(written.particles.id[i], last.id[i]);
        ASSERT_EQ(written.particles.position[i], last.position[i]) << "particle " << i;
        ASSERT_EQ(written.particles.velocity[i], last.velocity[i]) << "particle " << i;
    }
}
} // namespace mps::test
