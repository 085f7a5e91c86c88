// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- MPS velocity divergence, the gradient model applied to a vector field:
//      <div u>_i = d/n0 sum_j (u_j - u_i) . r_ij w / |r_ij|^2,   re = re_grad,
//  exact for linear fields on a perfect lattice. Walls and dummies count with their (zero)
//  velocity, which is the no-penetration condition seen by the fluid.
#include "kernel/weight.hpp"
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"

#include <vector>

namespace mps
{
inline Scalar divergence(std::size_t i, const std::vector<Vector>& x, const std::vector<Vector>& u,
                         std::span<const Neighbour> neighbours, const MpsParameters& parameters)
{
    const Scalar re = parameters.reGradient;
    Scalar sum = 0;
    for (const Neighbour& nb : neighbours)
    {
        if (nb.r >= re || nb.r < minimumDistanceRatio * re)
        {
            continue;
        }
        sum += (u[nb.j] - u[i]).dot(x[nb.j] - x[i]) * weight(nb.r, re) / (nb.r * nb.r);
    }
    return parameters.dimension / parameters.reference.n0Gradient * sum;
}
} // namespace mps
