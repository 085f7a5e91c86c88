// SPDX-License-Identifier: GPL-3.0-or-later
#include "sampling/sampleTimeFolders.hpp"

#include "core/Error.hpp"
#include "io/ParticleFile.hpp"
#include "sampling/Sampler.hpp"

namespace mps
{
std::vector<std::filesystem::path> sampleTimeFolders(const CaseFolder& caseFolder,
                                                     const std::vector<double>& times,
                                                     bool overwrite,
                                                     const std::function<void(double)>& onTime)
{
    if (times.empty())
    {
        throw Error("no time folder to sample in " + caseFolder.root().string());
    }
    const double l0 = Dictionary::fromFile(caseFolder.system("particleGenDict"))
                          .get<double>("spacing", positive());
    // Probe points are checked against the walls of the first state sampled.
    const ProbeDomain domain =
        probeDomainOf(readParticles(caseFolder.particleFile(times.front())).particles);
    Sampler sampler(caseFolder, times.front(), {1, overwrite, domain});
    if (!sampler.active())
    {
        throw Error(caseFolder.system("sampleDict").string() + ": not found: nothing to sample");
    }
    for (const double time : times)
    {
        const ParticleState state = readParticles(caseFolder.particleFile(time));
        sampler.sample(state.particles, state.time, l0);
        onTime(state.time);
    }
    return sampler.files();
}
} // namespace mps
