// SPDX-License-Identifier: GPL-3.0-or-later
#include "sampling/Probe.hpp"

namespace mps
{
std::unique_ptr<Probe> makeSurgeFront(const std::string& name, const Dictionary& dict);
std::unique_ptr<Probe> makeColumnHeight(const std::string& name, const Dictionary& dict);

const std::vector<std::string>& probeTypeNames()
{
    static const std::vector<std::string> names{"surgeFront", "columnHeight"};
    return names;
}

std::unique_ptr<Probe> makeProbe(const std::string& name, const Dictionary& dict)
{
    const std::string type = dict.getWord("type", probeTypeNames());
    if (type == "columnHeight")
    {
        return makeColumnHeight(name, dict);
    }
    return makeSurgeFront(name, dict);
}
} // namespace mps
