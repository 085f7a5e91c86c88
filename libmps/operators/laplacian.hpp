// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The MPS Laplacian (Koshizuka & Oka 1996; the part of Zhang & Wan 2011 section 2.1.3 lost in
//  the OCR):
//      <lap phi>_i = 2d / (lambda n0_lap) sum_j (phi_j - phi_i) w(|r_ij|),   re = re_lap.
//  It is exact for quadratic fields on a perfect lattice, by the definition of lambda.
#include "kernel/weight.hpp"
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"

#include <vector>

namespace mps
{
//- With a coefficient per pair, 2d / (lambda n0_lap) sum_j c_ij (phi_j - phi_i) w:
//  div(c grad phi) for a c that varies in space (coefficient(j) gives c_ij of i's pair with j).
template<class Field, class Coefficient>
auto laplacian(std::size_t i, const std::vector<Field>& phi, std::span<const Neighbour> nbs,
               const MpsParameters& parameters, Coefficient coefficient)
{
    Field sum = phi[i] - phi[i]; // zero of the field's type (scalar or vector)
    for (const Neighbour& nb : nbs)
    {
        sum += (coefficient(nb.j) * weight(nb.r, parameters.reLaplacian)) * (phi[nb.j] - phi[i]);
    }
    return Field(parameters.laplacianFactor() * sum);
}

//- The Laplacian of the header: c = 1 (1 * w is w exactly, so the sums are those of a loop
//  without the coefficient, bit for bit).
template<class Field>
auto laplacian(std::size_t i, const std::vector<Field>& phi, std::span<const Neighbour> nbs,
               const MpsParameters& parameters)
{
    return laplacian(i, phi, nbs, parameters, [](std::size_t) { return Scalar(1); });
}
} // namespace mps
