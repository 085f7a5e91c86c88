// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- system/mpsSchemes from text, for the tests of how its keys are read.
#include "core/Error.hpp"
#include "scheme/SchemeSettings.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mps::test
{
inline SchemeSettings readSchemes(const std::string& text)
{
    return SchemeSettings::read(Dictionary::fromString(text, "system/mpsSchemes"));
}

//- The message of the InputError that reading the text throws, or "" if it reads.
inline std::string schemesReadError(const std::string& text)
{
    try
    {
        readSchemes(text);
    }
    catch (const InputError& error)
    {
        return error.what();
    }
    return "";
}

//- Whether reading the text fails on an unknown option name with a message that names the
//  place ("system/mpsSchemes:LINE"), the word given and the valid names in their order.
inline ::testing::AssertionResult failsNamingTheValidOptions(const std::string& text,
                                                              const std::string& place,
                                                              const std::string& word,
                                                              const std::string& valid)
{
    const std::string message = schemesReadError(text);
    for (const std::string& part : {place, "'" + word + "'", valid})
    {
        if (message.find(part) == std::string::npos)
        {
            return ::testing::AssertionFailure() << "no '" << part << "' in: " << message;
        }
    }
    return ::testing::AssertionSuccess();
}
} // namespace mps::test
