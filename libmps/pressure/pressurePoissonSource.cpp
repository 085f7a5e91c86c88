// SPDX-License-Identifier: GPL-3.0-or-later
#include "pressure/pressurePoissonSource.hpp"

namespace mps
{
const std::vector<std::string>& sourceTermNames()
{
    static const std::vector<std::string> names{"numberDensity", "mixed"};
    return names;
}
} // namespace mps
