// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A probe set of system/sampleDict: a named measurement of the particle state, written as one
//  CSV row per sample time with a `time` column first. The set name is the CSV's name:
//  postProcessing/<set>/<startTime>/<set>.csv.
#include "dictionary/Dictionary.hpp"
#include "particles/Particles.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mps
{
class Probe
{
public:
    virtual ~Probe() = default;
    //- Column names after `time`.
    virtual std::vector<std::string> columns() const = 0;
    //- One value per column for the given state; l0 is the particle spacing.
    virtual std::vector<double> sample(const Particles& particles, double l0) const = 0;
};

const std::vector<std::string>& probeTypeNames();

//- The probe described by dict (one entry of sampleDict's `sets`), named name.
std::unique_ptr<Probe> makeProbe(const std::string& name, const Dictionary& dict);
} // namespace mps
