// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Rate of change of the number density, the time derivative of eq. (4) along the particle
//  velocities (Khayyer & Gotoh 2009, Coastal Eng. 56: 419-440, eq. 13):
//      Dn_i/Dt = sum_j dw/dr (r_ij . u_ij) / |r_ij| = - sum_j re (r_ij . u_ij) / |r_ij|^3,
//  with r_ij = r_j - r_i, u_ij = u_j - u_i, w = re/r - 1 and re = re_n. Every particle type
//  counts, as in n itself: walls and dummies move with u = 0. Positive when the neighbourhood
//  closes in (compression). It feeds the higher-order (HS) and error-compensating (ECS)
//  sources of the pressure Poisson equation (pressurePoissonSource.hpp).
#include "kernel/weight.hpp"
#include "neighbour/NeighbourList.hpp"

#include <algorithm>
#include <vector>

namespace mps
{
inline Scalar numberDensityRate(std::size_t i, const std::vector<Vector>& x,
                                const std::vector<Vector>& u,
                                std::span<const Neighbour> neighbours, Scalar re)
{
    Scalar sum = 0;
    for (const Neighbour& nb : neighbours)
    {
        if (nb.r >= re)
        {
            continue;
        }
        // The same distance floor as the weight, so two coincident particles stay finite.
        const Scalar r = std::max(nb.r, minimumDistanceRatio * re);
        sum += (x[nb.j] - x[i]).dot(u[nb.j] - u[i]) / (r * r * r);
    }
    return -re * sum;
}
} // namespace mps
