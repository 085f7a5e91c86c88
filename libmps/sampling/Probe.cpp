// SPDX-License-Identifier: GPL-3.0-or-later
#include "sampling/Probe.hpp"

#include <functional>
#include <map>

namespace mps
{
std::unique_ptr<Probe> makeSurgeFront(const std::string& name, const Dictionary& dict,
                                      const ProbeContext& context);
std::unique_ptr<Probe> makeColumnHeight(const std::string& name, const Dictionary& dict,
                                        const ProbeContext& context);
std::unique_ptr<Probe> makeWaterHeight(const std::string& name, const Dictionary& dict,
                                       const ProbeContext& context);
std::unique_ptr<Probe> makePointPressure(const std::string& name, const Dictionary& dict,
                                         const ProbeContext& context);
std::unique_ptr<Probe> makeWallForce(const std::string& name, const Dictionary& dict,
                                     const ProbeContext& context);
std::unique_ptr<Probe> makeNumberDensityError(const std::string& name, const Dictionary& dict);
std::unique_ptr<Probe> makeWallPenetration(const std::string& name, const Dictionary& dict,
                                           const ProbeContext& context);
std::unique_ptr<Probe> makeEnergy(const std::string& name, const Dictionary& dict,
                                  const ProbeContext& context);

namespace
{
using Factory =
    std::function<std::unique_ptr<Probe>(const std::string&, const Dictionary&,
                                         const ProbeContext&)>;

//- name -> factory; the one place a new probe type is added.
const std::map<std::string, Factory>& factories()
{
    //- For probes that need nothing beyond their own dictionary.
    const auto plain = [](auto make)
    {
        return [make](const std::string& name, const Dictionary& dict, const ProbeContext&)
        { return make(name, dict); };
    };
    static const std::map<std::string, Factory> table{
        {"surgeFront", makeSurgeFront},
        {"columnHeight", makeColumnHeight},
        {"waterHeight", makeWaterHeight},
        {"pressure", makePointPressure},
        {"force", makeWallForce},
        {"energy", makeEnergy},
        {"numberDensityError", plain(makeNumberDensityError)},
        {"wallPenetration", makeWallPenetration},
    };
    return table;
}
} // namespace

const std::vector<std::string>& probeTypeNames()
{
    static const std::vector<std::string> names{
        "surgeFront", "columnHeight", "waterHeight",       "pressure",
        "force",      "energy",       "numberDensityError", "wallPenetration"};
    return names;
}

std::unique_ptr<Probe> makeProbe(const std::string& name, const Dictionary& dict,
                                 const ProbeContext& context)
{
    const std::string type = dict.getWord("type", probeTypeNames());
    return factories().at(type)(name, dict, context);
}

NamedPoints readNamedPoints(const Dictionary& dict, const std::string& key,
                            const ProbeDomain& domain)
{
    const Dictionary points = dict.subDict(key);
    NamedPoints result;
    for (const std::string& name : points.keys())
    {
        result.names.push_back(name);
        result.points.push_back(readProbePoint(points, name, domain));
    }
    if (result.names.empty())
    {
        dict.error(key, "expected at least one named point, e.g. {P1: [0, 0, 0]}");
    }
    return result;
}
} // namespace mps
