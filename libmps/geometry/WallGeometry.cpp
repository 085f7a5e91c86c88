// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/WallGeometry.hpp"

#include "dictionary/Dictionary.hpp"

namespace mps
{
namespace
{
//- More layers than this is a typing slip, and it would push the lattice index out of range.
constexpr int maxLayers = 1000;
} // namespace

WallGeometry::WallGeometry(const Dictionary& dict)
    : name_(dict.get<std::string>("name")),
      layers_(dict.getOrDefault<int>(
          "layers", 3,
          Check<int>{[](const int& n) { return n >= 1 && n <= maxLayers; },
                     "an integer from 1 to " + std::to_string(maxLayers)}))
{
}
} // namespace mps
