// SPDX-License-Identifier: GPL-3.0-or-later
//- mpsParticleGen
//
//  Description
//      Makes the initial particles of an MPS case from system/particleGenDict: wall and dummy
//      particles of every wall, fluid particles of every fluid region, on one lattice of
//      spacing l0. Writes 0/particles.vtu, the counts per region and type to
//      0/particleGen.yaml, and the particles.pvd index. Nothing is written when the dictionary
//      has an error.
//
//  Usage
//      mpsParticleGen [-case DIR]
//
//  Example
//      cd tutorials/damBreak && mpsParticleGen
//      mpsParticleGen -case tutorials/damBreak
#include "core/Arguments.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "geometry/ParticleGenerator.hpp"
#include "io/CaseFolder.hpp"
#include "io/ParticleFile.hpp"
#include "io/atomicWrite.hpp"

#include <chrono>
#include <iostream>

namespace
{
const char* const usage = R"(mpsParticleGen

Description
    Makes the initial particles of an MPS case from system/particleGenDict: wall and dummy
    particles of every wall, fluid particles of every fluid region, on one lattice of
    spacing l0. Writes 0/particles.vtu, the counts per region and type to
    0/particleGen.yaml, and the particles.pvd index. Nothing is written when the dictionary
    has an error.

Usage
    mpsParticleGen [-case DIR]

Example
    cd tutorials/damBreak && mpsParticleGen
    mpsParticleGen -case tutorials/damBreak
)";

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

int main(int argc, char* argv[])
{
    try
    {
        const mps::Arguments args(argc, argv, usage, {});
        if (args.helpRequested())
        {
            std::cout << args.help();
            return 0;
        }
        const mps::CaseFolder caseFolder(args.casePath());
        const auto dictFile = caseFolder.system("particleGenDict");
        mps::Info << "Reading " << dictFile.string() << '\n';

        const auto start = std::chrono::steady_clock::now();
        const mps::ParticleGenerator generator(mps::Dictionary::fromFile(dictFile));
        const auto [particles, report] = generator.generate();
        mps::Info << '\n' << mps::reportText(report)
                  << mps::format("Generated %zu particles in %.3f s\n\n", particles.size(),
                                 secondsSince(start));

        // The particles first: the report and the index describe a file that exists.
        const auto particleFile = caseFolder.particleFile(0);
        mps::writeParticles(particleFile, particles, 0);
        const auto reportFile = caseFolder.timeFolder(0) / "particleGen.yaml";
        mps::atomicWriteText(reportFile, mps::reportYaml(report));
        caseFolder.writePvdIndex();
        mps::Info << "Wrote " << particleFile.string() << ", " << reportFile.string()
                  << " and particles.pvd\n\nEnd\n";
        return 0;
    }
    catch (const std::exception& e)
    {
        // mps::Error carries the place (file:line:col) in its message; anything else (a full
        // disk, say) is reported the same way rather than as an uncaught exception.
        std::cout.flush();
        std::cerr << "Error: " << e.what() << '\n';
        return 1;
    }
}
