// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/Log.hpp"

#include <cstdarg>
#include <cstdio>
#include <vector>

namespace mps
{
std::string format(const char* fmt, ...)
{
    va_list args;
    va_start(args, fmt);
    va_list copy;
    va_copy(copy, args);
    const int size = std::vsnprintf(nullptr, 0, fmt, copy);
    va_end(copy);
    std::vector<char> buffer(static_cast<std::size_t>(size) + 1);
    std::vsnprintf(buffer.data(), buffer.size(), fmt, args);
    va_end(args);
    return std::string(buffer.data(), static_cast<std::size_t>(size));
}
} // namespace mps
