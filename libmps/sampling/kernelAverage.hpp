// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The value of a particle field at an arbitrary point x, from the fluid and wall particles
//  within re of x (dummy particles carry no pressure and are left out):
//      shepard   p(x) = sum_j w_j p_j / sum_j w_j
//      linear    p(x) = a of the weighted least-squares fit p_j ~ a + b.(x_j - x)
//  with the bounded weight w(r) = (1 - r/re)^2. The MPS weight re/r - 1 is not used here: it is
//  singular at r = 0, so a point passing through a particle would jump to that particle's value.
//  The Shepard average is the value at the weighted centroid of the neighbours, not at x: at a
//  wall face the neighbours sit on one side only, and a hydrostatic column reads rho g delta low
//  (delta ~ 0.7 l0 into the fluid for re = 2.1 l0). The linear fit removes that bias (it is
//  exact for a linear field whatever the neighbour layout), which is why it is the default. It
//  falls back to Shepard where the fit is ill-posed (fewer than 2(d+1) neighbours or a nearly
//  singular normal matrix, e.g. a line of particles), and is clipped to the neighbours' range so
//  that a one-sided fit in a splash cannot overshoot. No neighbour: 0 (a dry sensor reads 0).
#include "particles/Particles.hpp"

#include <vector>

namespace mps
{
enum class Interpolation
{
    shepard,
    linear
};

double kernelAverage(const Particles& particles, const std::vector<Scalar>& field,
                     const Vector& x, double re, Interpolation interpolation);
} // namespace mps
