// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The MPS weight function, Zhang & Wan 2011 eq. (3) (Koshizuka & Oka 1996):
//      w(r) = re/r - 1   for 0 < r < re,   0 otherwise.
//  w is singular at r -> 0: distances are floored at minimumDistanceRatio*re so that two
//  coincident particles give a large but finite weight instead of infinity.
#include "core/Types.hpp"

namespace mps
{
//- Smallest distance, as a fraction of re, at which the weight is evaluated.
inline constexpr Scalar minimumDistanceRatio = 1.0e-3;

inline Scalar weight(Scalar r, Scalar re)
{
    if (r >= re)
    {
        return 0;
    }
    const Scalar rFloor = minimumDistanceRatio * re;
    return re / (r > rFloor ? r : rFloor) - 1;
}
} // namespace mps
