// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Info is the solver's standard output, Warning its standard error; both flush per line so that
//  a log written through a pipe (runApplication) shows progress as it happens.
#include <iostream>
#include <string>

namespace mps
{
inline std::ostream& Info = std::cout;
inline std::ostream& Warning = std::cerr;

//- printf-style formatting to std::string (used for aligned progress lines).
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
} // namespace mps
