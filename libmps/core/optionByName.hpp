// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  A scheme option chosen by name: its enum lists the values in the order of the names the
//  dictionary checks the word against (Dictionary::getWord and getWordOrDefault name the valid
//  ones to the user), so the value is the name's place in that list.
#include "core/Error.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace mps
{
template<class Enum>
Enum optionByName(const std::vector<std::string>& names, const std::string& name)
{
    const auto found = std::find(names.begin(), names.end(), name);
    if (found == names.end())
    {
        std::string valid;
        for (const std::string& n : names)
        {
            valid += " " + n;
        }
        throw Error("unknown option '" + name + "'; valid:" + valid);
    }
    return static_cast<Enum>(found - names.begin());
}
} // namespace mps
