// SPDX-License-Identifier: GPL-3.0-or-later
// `viscousTerm` in system/mpsSchemes (scheme/viscousTerm.hpp): atStart unless set, atPredicted
// read and named in the summary, an unknown name answered with the file, the line and the
// valid ones.
#include "readSchemes.hpp"

#include <gtest/gtest.h>

namespace
{
const std::string schemes = "radius: {numberDensity: 2.1, laplacian: 2.1}\n"
                            "gradient: symmetric\n"
                            "surfaceDetection: {type: numberDensity, beta: 0.97}\n";

TEST(ViscousTermSetting, atStartUnlessSet)
{
    EXPECT_EQ(mps::test::readSchemes(schemes).viscousTerm, mps::ViscousTerm::atStart);
}

TEST(ViscousTermSetting, atPredictedIsReadAndSummarised)
{
    const auto settings = mps::test::readSchemes(schemes + "viscousTerm: atPredicted\n");
    EXPECT_EQ(settings.viscousTerm, mps::ViscousTerm::atPredicted);
    EXPECT_NE(settings.summary().find("viscousTerm       atPredicted"), std::string::npos)
        << settings.summary();
}

TEST(ViscousTermSetting, unknownNameListsTheValidOnes)
{
    const std::string message = mps::test::schemesReadError(schemes + "viscousTerm: later\n");
    EXPECT_NE(message.find("system/mpsSchemes:4"), std::string::npos) << message;
    EXPECT_NE(message.find("'later'"), std::string::npos) << message;
    EXPECT_NE(message.find("atStart atPredicted"), std::string::npos) << message;
}
} // namespace
