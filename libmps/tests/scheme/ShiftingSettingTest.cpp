// SPDX-License-Identifier: GPL-3.0-or-later
// `shifting.nearSurface` in system/mpsSchemes (scheme/particleShifting.hpp): full unless set,
// tangential read and named in the summary, an unknown name answered with the file, the line
// and the valid ones.
#include "readSchemes.hpp"

#include <gtest/gtest.h>

namespace
{
const std::string schemes = "radius: {numberDensity: 2.1, laplacian: 2.1}\n"
                            "gradient: symmetric\n"
                            "surfaceDetection: {type: numberDensity, beta: 0.97}\n"
                            "shifting:\n"
                            "    coefficient: 4\n"; // line 5

TEST(ShiftingSetting, fullUnlessSet)
{
    const auto settings = mps::test::readSchemes(schemes);
    EXPECT_TRUE(settings.shifting.enabled);
    EXPECT_EQ(settings.shifting.nearSurface, mps::ShiftNearSurface::full);
}

TEST(ShiftingSetting, tangentialIsReadAndSummarised)
{
    const auto settings = mps::test::readSchemes(schemes + "    nearSurface: tangential\n");
    EXPECT_EQ(settings.shifting.nearSurface, mps::ShiftNearSurface::tangential);
    EXPECT_NE(settings.summary().find("coefficient 4, maxShift 0.2 l0, nearSurface tangential"),
              std::string::npos)
        << settings.summary();
}

TEST(ShiftingSetting, unknownNameListsTheValidOnes)
{
    EXPECT_TRUE(mps::test::failsNamingTheValidOptions(schemes + "    nearSurface: normal\n",
                                                      "system/mpsSchemes:6", "normal",
                                                      "full tangential"));
}
} // namespace
