// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The work of mpsSample: the probe sets of system/sampleDict sampled at each given time folder
//  (its particles.vtu, at the time stored in the file), by the Sampler mpsFoam uses in-run, with
//  l0 the `spacing` of system/particleGenDict as in the solver. The CSV files go to
//  postProcessing/<set>/<times.front()>/<set>.csv; an existing one is an error unless overwrite.
//  Returns the files written.
#include "io/CaseFolder.hpp"

#include <filesystem>
#include <functional>
#include <vector>

namespace mps
{
std::vector<std::filesystem::path> sampleTimeFolders(
    const CaseFolder& caseFolder, const std::vector<double>& times, bool overwrite,
    const std::function<void(double)>& onTime = [](double) {});
} // namespace mps
