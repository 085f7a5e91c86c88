// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/GenerationReport.hpp"

#include "core/Log.hpp"

#include <sstream>

namespace mps
{
namespace
{
std::string number(Scalar x) { return format("%.10g", x); }

std::string vectorText(const Vector& x, int dimension, const char* separator)
{
    std::string text = number(x[0]);
    for (int axis = 1; axis < dimension; ++axis)
    {
        text += separator + number(x[axis]);
    }
    return text;
}

std::string quoted(const std::string& word)
{
    std::string text = "'";
    for (const char c : word)
    {
        text += c == '\'' ? std::string("''") : std::string(1, c);
    }
    return text + "'";
}

void countsYaml(std::ostream& out, const RegionCount& region, const std::string& indent)
{
    out << indent << "particles: " << region.total() << '\n';
    for (const auto t : {ParticleType::fluid, ParticleType::wall, ParticleType::dummy})
    {
        out << indent << name(t) << ": " << region[t] << '\n';
    }
}

void droppedYaml(std::ostream& out, const RegionCount& region, const std::string& indent)
{
    if (region.kind == "wall")
    {
        out << indent << "onSurface: " << region.onSurface << '\n';
        return;
    }
    out << indent << "droppedInWalls: " << region.droppedInWalls << '\n';
    out << indent << "droppedNearWalls: " << region.droppedNearWalls << '\n';
}

std::string tableRow(const std::string& name, const std::string& kind, const RegionCount& r)
{
    return format("%-20s %-6s %10zu %10zu %10zu %10zu\n", name.c_str(), kind.c_str(),
                  r[ParticleType::fluid], r[ParticleType::wall], r[ParticleType::dummy],
                  r.total());
}
} // namespace

RegionCount GenerationReport::all() const
{
    RegionCount sum{"all", "", {0, 0, 0}};
    for (const auto& region : regions)
    {
        for (int t = 0; t < 3; ++t)
        {
            sum.count[t] += region.count[t];
        }
    }
    return sum;
}

std::string reportText(const GenerationReport& report)
{
    std::ostringstream out;
    out << "Lattice: " << report.dimension << "D, spacing l0 = " << number(report.spacing)
        << " m, origin (" << vectorText(report.origin, report.dimension, " ") << ")\n\n";
    out << format("%-20s %-6s %10s %10s %10s %10s\n", "region", "kind", "fluid", "wall", "dummy",
                  "total");
    for (const auto& region : report.regions)
    {
        out << tableRow(region.name, region.kind, region);
    }
    out << tableRow("all", "", report.all()) << '\n';
    for (const auto& region : report.regions)
    {
        if (region.kind == "fluid" && region.droppedInWalls + region.droppedNearWalls > 0)
        {
            out << format("Fluid '%s': dropped %zu lattice points in walls and %zu closer to a "
                          "wall than its clearance\n",
                          region.name.c_str(), region.droppedInWalls, region.droppedNearWalls);
        }
        if (region.kind == "wall" && region.onSurface > 0)
        {
            out << format("Wall '%s': %zu of its wall particles stand on its surface, in "
                          "place of fluid-side lattice points within its clearance\n",
                          region.name.c_str(), region.onSurface);
        }
    }
    out << "Bounding box: (" << vectorText(report.boundsMin, report.dimension, " ") << ") to ("
        << vectorText(report.boundsMax, report.dimension, " ") << ") m\n";
    for (const auto& warning : report.warnings)
    {
        out << "Warning: " << warning << '\n';
    }
    return out.str();
}

std::string reportYaml(const GenerationReport& report)
{
    std::ostringstream out;
    out << "# mpsParticleGen: the particles of 0/particles.vtu by region and type\n";
    out << "dimension: " << report.dimension << '\n';
    out << "spacing: " << number(report.spacing) << '\n';
    out << "origin: [" << vectorText(report.origin, report.dimension, ", ") << "]\n";
    countsYaml(out, report.all(), "");
    out << "boundingBox:\n";
    out << "  min: [" << vectorText(report.boundsMin, report.dimension, ", ") << "]\n";
    out << "  max: [" << vectorText(report.boundsMax, report.dimension, ", ") << "]\n";
    out << "regions:\n";
    for (const auto& region : report.regions)
    {
        out << "  - name: " << quoted(region.name) << '\n';
        out << "    kind: " << region.kind << '\n';
        countsYaml(out, region, "    ");
        droppedYaml(out, region, "    ");
    }
    out << "warnings:" << (report.warnings.empty() ? " []\n" : "\n");
    for (const auto& warning : report.warnings)
    {
        out << "  - " << quoted(warning) << '\n';
    }
    return out.str();
}
} // namespace mps
