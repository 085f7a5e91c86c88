// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/PvdIndex.hpp"

#include "TempFolder.hpp"

#include <gtest/gtest.h>

namespace mps::test
{
TEST(PvdIndex, listsEntriesInTimeOrder)
{
    const TempFolder folder;
    writePvdIndex(folder.path(), {{1.0, "1/particles.vtu"},
                                  {0.0, "0/particles.vtu"},
                                  {1.0 / 3.0, "0.33333333/particles.vtu"},
                                  {0.05, "0.05/particles.vtu"}});
    EXPECT_EQ(readText(folder / "particles.pvd"),
              "<?xml version=\"1.0\"?>\n"
              "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
              "  <Collection>\n"
              "    <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"0/particles.vtu\"/>\n"
              "    <DataSet timestep=\"0.05\" group=\"\" part=\"0\" file=\"0.05/particles.vtu\"/>\n"
              "    <DataSet timestep=\"0.3333333333\" group=\"\" part=\"0\" "
              "file=\"0.33333333/particles.vtu\"/>\n"
              "    <DataSet timestep=\"1\" group=\"\" part=\"0\" file=\"1/particles.vtu\"/>\n"
              "  </Collection>\n"
              "</VTKFile>\n");
    EXPECT_EQ(entries(folder.path()), std::vector<std::string>{"particles.pvd"});
}

TEST(PvdIndex, escapesFileNames)
{
    const TempFolder folder;
    writePvdIndex(folder.path(), {{0.0, "a&b\"c/particles.vtu"}});
    EXPECT_NE(readText(folder / "particles.pvd").find("file=\"a&amp;b&quot;c/particles.vtu\""),
              std::string::npos);
}

TEST(PvdIndex, emptyCollection)
{
    const TempFolder folder;
    writePvdIndex(folder.path(), {});
    EXPECT_NE(readText(folder / "particles.pvd").find("<Collection>\n  </Collection>"),
              std::string::npos);
}
} // namespace mps::test
