// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Number density, Zhang & Wan 2011 eq. (4): n_i = sum_{j != i} w(|r_ij|), re = re_n.
//  Every particle type counts as a neighbour: dummy wall layers exist to complete n near walls.
#include "kernel/weight.hpp"
#include "neighbour/NeighbourList.hpp"

#include <vector>

namespace mps
{
inline Scalar numberDensity(std::span<const Neighbour> neighbours, Scalar re)
{
    Scalar n = 0;
    for (const Neighbour& nb : neighbours)
    {
        n += weight(nb.r, re);
    }
    return n;
}

//- n_i for every particle with a row in the list; other entries are left as they are.
void numberDensity(const NeighbourList& neighbours, Scalar re, const std::vector<char>& hasRow,
                   std::vector<Scalar>& n);
} // namespace mps
