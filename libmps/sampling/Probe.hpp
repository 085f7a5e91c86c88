// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A probe set of system/sampleDict: a named measurement of the particle state, written as one
//  CSV row per sample time with a `time` column first. The set name is the CSV's name:
//  postProcessing/<set>/<startTime>/<set>.csv. The types, one file each:
//      surgeFront    leading edge of the main body of fluid along a direction   SurgeFront.cpp
//      columnHeight  height of the main body in a band at a wall                ColumnHeight.cpp
//      waterHeight   free-surface height on vertical gauge lines                WaterHeight.cpp
//      pressure      kernel-weighted pressure at points (walls included)        PointPressure.cpp
//      force         pressure force on a group of wall particles                WallForce.cpp
//      energy        kinetic and potential energy of the fluid                  Energy.cpp
//      numberDensityError  |n - n0| / n0 of the fluid away from the surface      NumberDensityError.cpp
//      wallPenetration     fluid particles that have gone into a wall            WallPenetration.cpp
//  Every set also takes `timeFilter` (TimeFilter.hpp).
#include "dictionary/Dictionary.hpp"
#include "particles/Particles.hpp"
#include "sampling/probeDomain.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mps
{
//- What a probe may need beyond its own dictionary: the fluid's constants, read by the Sampler
//  from constant/transportProperties and constant/g.
struct ProbeContext
{
    double rho = 1000;
    Vector g = Vector(0, 0, -9.81);
    //- Where probe points may lie (probeDomain.hpp); unbounded when not known.
    ProbeDomain domain;
};

class Probe
{
public:
    virtual ~Probe() = default;
    //- Column names after `time`.
    virtual std::vector<std::string> columns() const = 0;
    //- One value per column for the given state; l0 is the particle spacing. A probe depends on
    //  the state only (never on earlier samples), so in-run and mpsSample values agree.
    virtual std::vector<double> sample(const Particles& particles, double l0) const = 0;
};

const std::vector<std::string>& probeTypeNames();

//- The probe described by dict (one entry of sampleDict's `sets`), named name.
std::unique_ptr<Probe> makeProbe(const std::string& name, const Dictionary& dict,
                                 const ProbeContext& context = {});

//- A map of named points (`points: {P1: [x, y, z], ...}`) in file order; an error when empty or
//  when a point lies outside domain.
struct NamedPoints
{
    std::vector<std::string> names;
    std::vector<Vector> points;
};
NamedPoints readNamedPoints(const Dictionary& dict, const std::string& key,
                            const ProbeDomain& domain);
} // namespace mps
