// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/atomicWrite.hpp"

#include "TempFolder.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace mps::test
{
TEST(atomicWrite, writesTextAndCreatesParentFolders)
{
    const TempFolder folder;
    const auto file = folder / "a/b/note.txt";
    atomicWriteText(file, "hello\n");
    EXPECT_EQ(readText(file), "hello\n");
    EXPECT_EQ(entries(file.parent_path()), std::vector<std::string>{"note.txt"});
}

TEST(atomicWrite, replacesAnExistingFile)
{
    const TempFolder folder;
    const auto file = folder / "note.txt";
    writeText(file, "old");
    atomicWriteText(file, "new");
    EXPECT_EQ(readText(file), "new");
    EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"note.txt"});
}

TEST(atomicWrite, writerGetsAHiddenTemporaryBesideTheTarget)
{
    const TempFolder folder;
    const auto file = folder / "particles.vtu";
    std::filesystem::path seen;
    atomicWrite(file,
                [&seen](const std::filesystem::path& temporary)
                {
                    seen = temporary;
                    writeText(temporary, "data");
                });
    EXPECT_EQ(seen.parent_path(), file.parent_path());
    EXPECT_EQ(seen.filename().string().rfind(".particles.vtu.tmp.", 0), 0u) << seen;
    EXPECT_EQ(readText(file), "data");
}

TEST(atomicWrite, throwingWriterLeavesOldFileAndNoTemporary)
{
    const TempFolder folder;
    const auto file = folder / "particles.vtu";
    writeText(file, "old content");
    const auto tornWriter = [](const std::filesystem::path& temporary)
    {
        writeText(temporary, "half of the new cont");
        throw std::runtime_error("disk full");
    };
    EXPECT_THROW(atomicWrite(file, tornWriter), std::runtime_error);
    EXPECT_EQ(readText(file), "old content");
    EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"particles.vtu"});
}

TEST(atomicWrite, throwingWriterCreatesNoTarget)
{
    const TempFolder folder;
    const auto file = folder / "particles.vtu";
    const auto failing = [](const std::filesystem::path&) { throw std::runtime_error("no"); };
    EXPECT_THROW(atomicWrite(file, failing), std::runtime_error);
    EXPECT_TRUE(entries(folder.path()).empty());
}

TEST(atomicWrite, writerThatWritesNothingIsAnError)
{
    const TempFolder folder;
    const auto file = folder / "particles.vtu";
    EXPECT_THROW(atomicWrite(file, [](const std::filesystem::path&) {}), std::exception);
    EXPECT_TRUE(entries(folder.path()).empty());
}
} // namespace mps::test
