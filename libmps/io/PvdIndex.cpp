// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/PvdIndex.hpp"

#include "io/atomicWrite.hpp"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <sstream>

namespace mps
{
namespace
{
//- %.10g: two digits more than time folder names carry, so distinct folders never share a
//  timestep in ParaView's time list.
std::string timestep(double time)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", time);
    return text;
}

std::string xmlAttribute(const std::string& value)
{
    std::string escaped;
    for (const char c : value)
    {
        switch (c)
        {
            case '&': escaped += "&amp;"; break;
            case '<': escaped += "&lt;"; break;
            case '>': escaped += "&gt;"; break;
            case '"': escaped += "&quot;"; break;
            case '\'': escaped += "&apos;"; break;
            default: escaped += c;
        }
    }
    return escaped;
}
} // namespace

void writePvdIndex(const std::filesystem::path& caseDir, std::vector<PvdEntry> entries)
{
    std::stable_sort(entries.begin(), entries.end(),
                     [](const PvdEntry& a, const PvdEntry& b) { return a.time < b.time; });
    const char* byteOrder = std::endian::native == std::endian::big ? "BigEndian" : "LittleEndian";
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"" << byteOrder << "\">\n"
        << "  <Collection>\n";
    for (const auto& entry : entries)
    {
        xml << "    <DataSet timestep=\"" << timestep(entry.time)
            << "\" group=\"\" part=\"0\" file=\"" << xmlAttribute(entry.file) << "\"/>\n";
    }
    xml << "  </Collection>\n"
        << "</VTKFile>\n";
    atomicWriteText(caseDir / "particles.pvd", xml.str());
}
} // namespace mps
