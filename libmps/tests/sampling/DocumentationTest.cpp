// SPDX-License-Identifier: GPL-3.0-or-later
//- Every probe's header example is a valid sampleDict: parsed and built here, with every key
//  known, so the documentation cannot drift from the parser.
#include "sampling/Probe.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace mps::test
{
namespace
{
//- The lines after "Example (system/sampleDict)" that are indented "//      ", unindented.
std::string exampleBlock(const std::string& file)
{
    std::ifstream stream(std::string(MPS_SOURCE_DIR) + "/libmps/sampling/" + file);
    std::ostringstream block;
    bool inside = false;
    for (std::string line; std::getline(stream, line);)
    {
        if (line.find("Example (system/sampleDict)") != std::string::npos)
        {
            inside = true;
        }
        else if (inside && line.rfind("//      ", 0) == 0)
        {
            block << line.substr(8) << '\n';
        }
        else if (inside)
        {
            break;
        }
    }
    return block.str();
}
} // namespace

class ProbeDocumentation : public ::testing::TestWithParam<const char*>
{
};

TEST_P(ProbeDocumentation, ExampleParsesWithEveryKeyKnown)
{
    const std::string text = exampleBlock(GetParam());
    ASSERT_FALSE(text.empty()) << GetParam() << " has no example block";
    const Dictionary dict = Dictionary::fromString(text, GetParam());
    const Dictionary sets = dict.subDict("sets");
    ASSERT_FALSE(sets.keys().empty());
    for (const std::string& name : sets.keys())
    {
        const Dictionary set = sets.subDict(name);
        set.found("timeFilter"); // read by the Sampler
        EXPECT_FALSE(makeProbe(name, set)->columns().empty());
    }
    EXPECT_NO_THROW(dict.checkUnknownKeys());
}

INSTANTIATE_TEST_SUITE_P(Probes, ProbeDocumentation,
                         ::testing::Values("SurgeFront.cpp", "ColumnHeight.cpp", "WaterHeight.cpp",
                                           "PointPressure.cpp", "WallForce.cpp", "Energy.cpp",
                                           "NumberDensityError.cpp", "WallPenetration.cpp",
                                           "Sampler.hpp"));
} // namespace mps::test
