// SPDX-License-Identifier: GPL-3.0-or-later
// `collision.wallResponse` in system/mpsSchemes (boundary/collision.hpp): equalMass unless set,
// reflect read and named in the summary, an unknown name answered with the file, the line and
// the valid ones.
#include "readSchemes.hpp"

#include <gtest/gtest.h>

namespace
{
const std::string schemes = "radius: {numberDensity: 2.1, laplacian: 2.1}\n"
                            "gradient: symmetric\n"
                            "surfaceDetection: {type: numberDensity, beta: 0.97}\n"
                            "collision:\n"
                            "    distance: 0.5\n"
                            "    restitution: 0.2\n"; // line 6

TEST(WallResponseSetting, equalMassUnlessSet)
{
    const auto settings = mps::test::readSchemes(schemes);
    EXPECT_TRUE(settings.collision.enabled);
    EXPECT_EQ(settings.collision.wallResponse, mps::WallResponse::equalMass);
}

TEST(WallResponseSetting, reflectIsReadAndSummarised)
{
    const auto settings = mps::test::readSchemes(schemes + "    wallResponse: reflect\n");
    EXPECT_EQ(settings.collision.wallResponse, mps::WallResponse::reflect);
    EXPECT_NE(settings.summary().find("restitution 0.2, wallResponse reflect"), std::string::npos)
        << settings.summary();
}

TEST(WallResponseSetting, unknownNameListsTheValidOnes)
{
    EXPECT_TRUE(mps::test::failsNamingTheValidOptions(schemes + "    wallResponse: bounce\n",
                                                      "system/mpsSchemes:7", "bounce",
                                                      "equalMass reflect"));
}
} // namespace
