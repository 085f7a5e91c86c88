// SPDX-License-Identifier: GPL-3.0-or-later
//- The strict reader: values convert exactly, and every error names the file, line and column
//  and what was expected; unknown keys suggest the nearest valid one.
#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"

#include <gtest/gtest.h>

namespace
{
std::string errorOf(const std::function<void()>& f)
{
    try
    {
        f();
    }
    catch (const mps::InputError& e)
    {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}

TEST(Dictionary, readsNumbersWordsVectorsAndLists)
{
    const auto dict = mps::Dictionary::fromString(
        "nu: 1.0e-06\nsteps: 20\nflag: yes\nname: tank\ng: [0, 0, -9.8]\nlist: [1, .5]\n"
        "sub:\n    beta: 0.97\n",
        "system/x");
    EXPECT_EQ(dict.get<double>("nu"), 1.0e-6);
    EXPECT_EQ(dict.get<int>("steps"), 20);
    EXPECT_TRUE(dict.get<bool>("flag"));
    EXPECT_EQ(dict.get<std::string>("name"), "tank");
    EXPECT_EQ(dict.get<mps::Vector>("g"), mps::Vector(0, 0, -9.8));
    EXPECT_EQ(dict.get<std::vector<double>>("list"), (std::vector<double>{1.0, 0.5}));
    EXPECT_EQ(dict.subDict("sub").get<double>("beta"), 0.97);
    EXPECT_EQ(dict.getOrDefault<double>("absent", 2.5), 2.5);
    EXPECT_NO_THROW(dict.checkUnknownKeys());
}

TEST(Dictionary, errorsNameFileLineAndExpectation)
{
    const auto dict =
        mps::Dictionary::fromString("endTime: soon\ndeltaT: -1\nsolver: PGC\n", "system/ctl");
    EXPECT_EQ(errorOf([&] { dict.get<double>("endTime"); }),
              "system/ctl:1:10: 'endTime': expected a number, found 'soon'");
    EXPECT_EQ(errorOf([&] { dict.get<double>("deltaT", mps::positive()); }),
              "system/ctl:2:9: 'deltaT': expected a number > 0, found '-1'");
    EXPECT_EQ(errorOf([&] { dict.getWord("solver", {"PCG", "cholmod"}); }),
              "system/ctl:3:9: 'solver': unknown solver 'PGC'; valid solver names are: PCG "
              "cholmod");
    EXPECT_NE(errorOf([&] { dict.get<double>("writeInterval"); }).find("'writeInterval': missing"),
              std::string::npos);
}

TEST(Dictionary, unknownKeySuggestsNearest)
{
    const auto dict = mps::Dictionary::fromString("endTime: 1\nwriteIntervall: 0.1\n", "ctl");
    dict.get<double>("endTime");
    dict.found("writeInterval");
    EXPECT_EQ(errorOf([&] { dict.checkUnknownKeys(); }),
              "ctl:2:1: unknown key 'writeIntervall'; did you mean 'writeInterval'?");
}

TEST(Dictionary, aRepeatedKeyIsAnError)
{
    // yaml-cpp would answer 1 and ignore the edit on line 3.
    EXPECT_EQ(errorOf([] { mps::Dictionary::fromString("endTime: 1\nmaxCo: 0.2\nendTime: 2\n",
                                                        "ctl"); }),
              "ctl:3:1: key 'endTime' appears twice (first at ctl:1:1)");
    EXPECT_EQ(errorOf([] { mps::Dictionary::fromString("walls:\n  - {name: a, name: b}\n",
                                                        "gen"); }),
              "gen:2:15: key 'name' appears twice (first at gen:2:6)");
}

TEST(Dictionary, malformedYamlNamesThePlace)
{
    const std::string message =
        errorOf([] { mps::Dictionary::fromString("a: [1, 2\nb: 3\n", "system/bad"); });
    EXPECT_EQ(message.rfind("system/bad:", 0), 0u) << message;
    EXPECT_NE(message.find("malformed YAML"), std::string::npos) << message;
    EXPECT_NE(errorOf([] { mps::Dictionary::fromFile("/nonexistent/controlDict"); })
                  .find("cannot open"),
              std::string::npos);
}
} // namespace
