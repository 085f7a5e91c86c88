// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Wall-clock seconds from a steady clock, for the phase times and progress lines.
#include <chrono>

namespace mps
{
inline double wallClock()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
} // namespace mps
