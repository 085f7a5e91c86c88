// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  Reference values of MPS, taken on a perfect lattice of spacing l0 around an interior particle
//  (Koshizuka & Oka 1996):
//      n0          = sum_j w(|r_ij|)                     with re = re_n   (number density)
//      n0Gradient  = the same sum                        with re = re_grad
//      n0Laplacian = the same sum                        with re = re_lap
//      lambda      = sum_j w |r_ij|^2 / sum_j w          with re = re_lap (in m^2)
//  The lattice is square (2D) or cubic (3D), as written by mpsParticleGen.
#include "core/Types.hpp"

namespace mps
{
struct ReferenceValues
{
    Scalar n0 = 0;
    Scalar n0Gradient = 0;
    Scalar n0Laplacian = 0;
    Scalar lambda = 0; // m^2
};

//- Sum of w over the lattice points within re of the origin (re in units of l0 or metres, the
//  same unit as l0).
Scalar latticeNumberDensity(int dimension, Scalar l0, Scalar re);

//- lambda = sum w r^2 / sum w over the same lattice (same unit as l0, squared).
Scalar latticeLambda(int dimension, Scalar l0, Scalar re);

ReferenceValues referenceValues(int dimension, Scalar l0, Scalar reNumberDensity,
                                Scalar reGradient, Scalar reLaplacian);
} // namespace mps
