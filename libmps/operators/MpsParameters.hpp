// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- The constants every MPS operator needs: dimension d, spacing l0, the interaction radii (in
//  metres), the lattice reference values, and the fluid's rho, nu and g.
#include "core/Types.hpp"
#include "kernel/ReferenceValues.hpp"

namespace mps
{
struct MpsParameters
{
    int dimension = 3;
    Scalar l0 = 0;
    Scalar reNumberDensity = 0; // re_n  [m]
    Scalar reGradient = 0;      // re_grad [m]
    Scalar reLaplacian = 0;     // re_lap [m]
    ReferenceValues reference;
    Scalar rho = 1000;
    Scalar nu = 1.0e-6;
    Vector g = Vector(0, 0, -9.81);

    //- 2d / (lambda n0_lap): the factor of the MPS Laplacian.
    Scalar laplacianFactor() const
    {
        return 2.0 * dimension / (reference.lambda * reference.n0Laplacian);
    }
    //- Largest radius any operator uses: the neighbour lists are built at this radius.
    Scalar largestRadius() const;
};
} // namespace mps
