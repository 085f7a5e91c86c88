// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  One entry of a neighbour list: the neighbour's index and its distance.
#include "core/Types.hpp"

#include <cstdint>

namespace mps
{
struct Neighbour
{
    std::uint32_t j;
    Scalar r;
};
} // namespace mps
