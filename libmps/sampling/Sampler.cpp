// SPDX-License-Identifier: GPL-3.0-or-later
#include "sampling/Sampler.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"

namespace mps
{
ProbeContext readProbeContext(const CaseFolder& caseFolder)
{
    ProbeContext context;
    if (std::filesystem::exists(caseFolder.constant("transportProperties")))
    {
        const auto transport = Dictionary::fromFile(caseFolder.constant("transportProperties"));
        context.rho = transport.get<double>("rho", positive());
    }
    if (std::filesystem::exists(caseFolder.constant("g")))
    {
        context.g = Dictionary::fromFile(caseFolder.constant("g")).get<Vector>("g");
    }
    return context;
}

std::vector<ProbeSet> readProbeSets(const Dictionary& sampleDict, const ProbeContext& context)
{
    std::vector<ProbeSet> result;
    const Dictionary sets = sampleDict.subDict("sets");
    for (const std::string& name : sets.keys())
    {
        const Dictionary set = sets.subDict(name);
        result.push_back(
            {name, makeProbe(name, set, context),
             TimeFilter(set.getOrDefault<double>("timeFilter", 0.0, nonNegative()))});
    }
    sampleDict.checkUnknownKeys();
    return result;
}

Sampler::Sampler(const CaseFolder& caseFolder, double startTime, SamplerOptions options)
    : options_(options)
{
    const auto file = caseFolder.system("sampleDict");
    if (!std::filesystem::exists(file))
    {
        return;
    }
    ProbeContext context = readProbeContext(caseFolder);
    context.domain = options_.domain;
    for (ProbeSet& set : readProbeSets(Dictionary::fromFile(file), context))
    {
        const auto folder = caseFolder.root() / "postProcessing" / set.name / timeName(startTime);
        const auto path = folder / (set.name + ".csv");
        probes_.push_back({std::move(set), path, {}});
    }
    //- Files are opened only once every set is known to be valid: a typo leaves no empty CSV.
    for (auto& entry : probes_)
    {
        if (!options_.overwrite && std::filesystem::exists(entry.path))
        {
            throw Error(entry.path.string() + " exists (written in-run by mpsFoam?): "
                        "use -overwrite to replace it");
        }
        std::filesystem::create_directories(entry.path.parent_path());
        entry.csv.open(entry.path, std::ios::trunc);
        if (!entry.csv)
        {
            throw Error("cannot write " + entry.path.string());
        }
        entry.csv << "time";
        for (const auto& column : entry.set.probe->columns())
        {
            entry.csv << ',' << column;
        }
        entry.csv << '\n' << std::flush;
    }
}

void Sampler::sample(const Particles& particles, double time, double l0)
{
    if (calls_++ % options_.every != 0)
    {
        return;
    }
    for (auto& entry : probes_)
    {
        entry.csv << format("%.10g", time);
        for (const double value : entry.set.filter.apply(time, entry.set.probe->sample(particles, l0)))
        {
            entry.csv << format(",%.10g", value);
        }
        entry.csv << '\n' << std::flush;
    }
}

std::vector<std::filesystem::path> Sampler::files() const
{
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : probes_)
    {
        paths.push_back(entry.path);
    }
    return paths;
}
} // namespace mps
