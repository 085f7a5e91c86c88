// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- The time folders mpsSample works on, OpenFOAM style: all of them, the latest only, or those
//  of `-time` ranges: "0.5" (one time), "0.1:0.5" (both ends included), "0.5:" and ":0.5" (open),
//  several separated by commas ("0,0.5:1"). A range that selects nothing is an error naming it.
#include <optional>
#include <string>
#include <vector>

namespace mps
{
std::vector<double> selectTimes(const std::vector<double>& times, bool latestOnly,
                                const std::optional<std::string>& ranges);
} // namespace mps
