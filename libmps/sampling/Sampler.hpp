// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The probe sets of system/sampleDict and their CSV files. Each set writes
//  postProcessing/<set>/<startTime>/<set>.csv, a header line (`time,<columns>`) then one row per
//  sample, flushed as it is written so a killed run keeps every sample taken. A restart writes
//  a new <startTime> folder, in the OpenFOAM manner, and leaves earlier ones alone.
//
//  Example (system/sampleDict)
//      sets:
//          surgeFront:
//              type: surgeFront
//              origin: [0, 0, 0]
//              direction: [1, 0, 0]
#include "io/CaseFolder.hpp"
#include "sampling/Probe.hpp"

#include <fstream>
#include <memory>
#include <vector>

namespace mps
{
class Sampler
{
public:
    //- Reads system/sampleDict when present; without it the sampler does nothing.
    Sampler(const CaseFolder& caseFolder, double startTime);

    bool active() const { return !probes_.empty(); }
    void sample(const Particles& particles, double time, double l0);

private:
    struct ProbeFile
    {
        std::unique_ptr<Probe> probe;
        std::ofstream csv;
    };
    std::vector<ProbeFile> probes_;
};
} // namespace mps
