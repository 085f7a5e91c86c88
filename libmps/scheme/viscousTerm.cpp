// SPDX-License-Identifier: GPL-3.0-or-later
#include "scheme/viscousTerm.hpp"

#include "core/optionByName.hpp"

namespace mps
{
const std::vector<std::string>& viscousTermNames()
{
    static const std::vector<std::string> names{"atStart", "atPredicted"};
    return names;
}

ViscousTerm viscousTerm(const std::string& name)
{
    return optionByName<ViscousTerm>(viscousTermNames(), name);
}
} // namespace mps
