// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The probe sets of system/sampleDict and their CSV files. Each set writes
//  postProcessing/<set>/<startTime>/<set>.csv, a header line (`time,<columns>`) then one row per
//  sample, flushed as it is written so a killed run keeps every sample taken. A restart writes
//  a new <startTime> folder, in the OpenFOAM manner, and leaves earlier ones alone. Values are
//  written with 10 significant digits. The same class serves mpsFoam (in-run, every
//  `sampleEvery` steps of controlDict) and mpsSample (over written time folders), so both give
//  the same numbers for the same particle state.
//
//  Example (system/sampleDict)
//      sets:
//          surgeFront:
//              type: surgeFront
//              origin: [0, 0, 0]
//              direction: [1, 0, 0]
//          energy:
//              type: energy
//              timeFilter: 0.01   # s, any set: low-pass filter (TimeFilter.hpp)
#include "io/CaseFolder.hpp"
#include "sampling/Probe.hpp"
#include "sampling/TimeFilter.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

namespace mps
{
struct SamplerOptions
{
    //- Sample on every N-th call of sample() (the first call always samples).
    long every = 1;
    //- False: an existing CSV is an error rather than replaced (mpsSample without -overwrite).
    bool overwrite = true;
    //- Where probe points may lie (probeDomainOf the particles); unbounded: not checked.
    ProbeDomain domain = {};
};

//- A probe set of sampleDict: its name, its probe and its time filter.
struct ProbeSet
{
    std::string name;
    std::unique_ptr<Probe> probe;
    TimeFilter filter;
};

//- Every set of a sampleDict, every key checked (the reader of etc/caseDicts/annotated/sampleDict).
std::vector<ProbeSet> readProbeSets(const Dictionary& sampleDict, const ProbeContext& context);

class Sampler
{
public:
    //- Reads system/sampleDict when present; without it the sampler does nothing.
    Sampler(const CaseFolder& caseFolder, double startTime, SamplerOptions options = {});

    bool active() const { return !probes_.empty(); }
    void sample(const Particles& particles, double time, double l0);

    //- The CSV files written, one per set, in sampleDict order.
    std::vector<std::filesystem::path> files() const;

private:
    struct ProbeFile
    {
        ProbeSet set;
        std::filesystem::path path;
        std::ofstream csv;
    };
    std::vector<ProbeFile> probes_;
    SamplerOptions options_;
    long calls_ = 0;
};

//- rho and g from constant/transportProperties and constant/g (defaults where absent); the
//  solver checks those files' other keys.
ProbeContext readProbeContext(const CaseFolder& caseFolder);
} // namespace mps
