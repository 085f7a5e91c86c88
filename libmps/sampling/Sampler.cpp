// SPDX-License-Identifier: GPL-3.0-or-later
#include "sampling/Sampler.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"

#include <filesystem>

namespace mps
{
Sampler::Sampler(const CaseFolder& caseFolder, double startTime)
{
    const auto file = caseFolder.system("sampleDict");
    if (!std::filesystem::exists(file))
    {
        return;
    }
    const Dictionary dict = Dictionary::fromFile(file);
    const Dictionary sets = dict.subDict("sets");
    for (const std::string& name : sets.keys())
    {
        ProbeFile entry{makeProbe(name, sets.subDict(name)), {}};
        const auto folder = caseFolder.root() / "postProcessing" / name / timeName(startTime);
        std::filesystem::create_directories(folder);
        const auto csv = folder / (name + ".csv");
        entry.csv.open(csv, std::ios::trunc);
        if (!entry.csv)
        {
            throw Error("cannot write " + csv.string());
        }
        entry.csv << "time";
        for (const auto& column : entry.probe->columns())
        {
            entry.csv << ',' << column;
        }
        entry.csv << '\n';
        probes_.push_back(std::move(entry));
    }
    dict.checkUnknownKeys();
}

void Sampler::sample(const Particles& particles, double time, double l0)
{
    for (auto& entry : probes_)
    {
        entry.csv << format("%.10g", time);
        for (const double value : entry.probe->sample(particles, l0))
        {
            entry.csv << format(",%.10g", value);
        }
        entry.csv << '\n' << std::flush;
    }
}
} // namespace mps
