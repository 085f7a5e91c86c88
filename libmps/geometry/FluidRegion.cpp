// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/FluidRegion.hpp"

#include "dictionary/Dictionary.hpp"

namespace mps
{
FluidRegion::FluidRegion(const Dictionary& dict) : name_(dict.get<std::string>("name")) {}
} // namespace mps
