// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- particles.pvd: the ParaView collection that lists every <time>/particles.vtu of a case.
//  VTK 9.1 has no .pvd writer, so this small XML file is written here (atomically).
#include <filesystem>
#include <string>
#include <vector>

namespace mps
{
struct PvdEntry
{
    double time;
    std::string file; // relative to the case folder, e.g. "0.1/particles.vtu"
};

//- Writes caseDir/particles.pvd listing entries in increasing time.
void writePvdIndex(const std::filesystem::path& caseDir, std::vector<PvdEntry> entries);
} // namespace mps
