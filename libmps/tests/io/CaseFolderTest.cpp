// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/CaseFolder.hpp"

#include "TempFolder.hpp"

#include <gtest/gtest.h>

namespace mps::test
{
TEST(timeName, table)
{
    const std::vector<std::pair<double, std::string>> table{
        {0, "0"},
        {-0.0, "0"},
        {0.05, "0.05"},
        {1, "1"},
        {2.8, "2.8"},
        {1e-4, "0.0001"},
        {1e-6, "0.000001"},
        {1e6, "1000000"},
        {10, "10"},
        {12.5, "12.5"},
        {0.1 + 0.2, "0.3"},
        {0.05 * 3, "0.15"},
        {1.0 / 3.0, "0.33333333"},
        {123.456789, "123.45679"},
        {9.999999999, "10"},
        {2.5e-6, "0.0000025"},
        {-0.5, "-0.5"},
        {123456789, "123456790"},
    };
    for (const auto& [time, name] : table)
    {
        EXPECT_EQ(timeName(time), name) << "time " << time;
    }
}

TEST(timeName, neverExponentForTimesOfARun)
{
    for (double t = 1e-6; t <= 1e6; t *= 1.37)
    {
        const std::string name = timeName(t);
        EXPECT_EQ(name.find_first_of("eE"), std::string::npos) << name;
        EXPECT_NEAR(std::stod(name), t, t * 1e-7) << name;
    }
}

TEST(CaseFolder, paths)
{
    const CaseFolder folder("case");
    EXPECT_EQ(folder.system("controlDict"), std::filesystem::path("case/system/controlDict"));
    EXPECT_EQ(folder.constant("particles.vtu"),
              std::filesystem::path("case/constant/particles.vtu"));
    EXPECT_EQ(folder.timeFolder(0.05), std::filesystem::path("case/0.05"));
    EXPECT_EQ(folder.particleFile(2.8), std::filesystem::path("case/2.8/particles.vtu"));
}

class CaseFolderTimes : public ::testing::Test
{
protected:
    CaseFolderTimes()
    {
        for (const char* name : {"10", "0.1", "0", "1", "0.05"})
        {
            writeText(root_ / name / "particles.vtu", "stub");
        }
        std::filesystem::create_directories(root_ / "0.2"); // no particles.vtu
        writeText(root_ / "0.3/other.vtu", "stub");
        writeText(root_ / "system/particles.vtu", "stub");
        writeText(root_ / "1e/particles.vtu", "stub");
        writeText(root_ / "0.5x/particles.vtu", "stub");
        writeText(root_ / "constant/particles.vtu", "stub");
        writeText(root_ / "7", "a file, not a folder");
    }
    TempFolder root_;
};

TEST_F(CaseFolderTimes, numericOrderIgnoringOtherFolders)
{
    const CaseFolder folder(root_.path());
    EXPECT_EQ(folder.times(), (std::vector<double>{0, 0.05, 0.1, 1, 10}));
    EXPECT_EQ(folder.latestTime(), 10.0);
}

TEST_F(CaseFolderTimes, pvdIndexFollowsTheFolders)
{
    const CaseFolder folder(root_.path());
    folder.writePvdIndex();
    const std::string pvd = readText(root_ / "particles.pvd");
    std::size_t last = 0;
    for (const char* name : {"\"0/", "\"0.05/", "\"0.1/", "\"1/", "\"10/"})
    {
        const auto at = pvd.find(std::string("file=") + name + "particles.vtu\"");
        ASSERT_NE(at, std::string::npos) << name << " in\n" << pvd;
        EXPECT_GT(at, last) << name << " out of order in\n" << pvd;
        last = at;
    }
    EXPECT_EQ(pvd.find("0.2/"), std::string::npos);
    EXPECT_EQ(pvd.find("system"), std::string::npos);
}

TEST(CaseFolder, noTimesInAnEmptyOrMissingFolder)
{
    const TempFolder root;
    EXPECT_TRUE(CaseFolder(root.path()).times().empty());
    EXPECT_FALSE(CaseFolder(root.path()).latestTime());
    EXPECT_TRUE(CaseFolder(root / "missing").times().empty());
}
} // namespace mps::test
