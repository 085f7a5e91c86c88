// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The Laplacian of the pressure Poisson equation, chosen by `pressureLaplacian` in
//  system/mpsSchemes:
//    standard     <lap phi>_i = 2d / (lambda n0_lap) sum_j (phi_j - phi_i) w(|r_ij|)
//                 (Koshizuka & Oka 1996; laplacian.hpp), w = re/r - 1;
//    higherOrder  <lap phi>_i = c_HL sum_j (phi_j - phi_i) re / |r_ij|^3             (HL)
//                 (Khayyer & Gotoh 2010, Appl. Ocean Res. 32: 124-131, in 2D; 2012, Appl.
//                 Ocean Res. 37: 120-126, in 3D): the divergence of the kernel gradient
//                 instead of a weighted average, whose kernel for w = re/r - 1 is
//                 proportional to re / r^3. It weights close pairs much more strongly, which
//                 stiffens the response to clustering and smooths the pressure.
//    divergenceOfGradient  the divergence of the gradient (symmetric or corrected) that
//                 corrects the velocity, A = G^T G at re_grad: the correction is then an exact
//                 projection and never adds kinetic energy (pressure/divergenceOfGradient.hpp;
//                 re_lap is then the viscosity's and the stabilization's only).
//  standard and higherOrder use re = re_lap and sum over fluid and wall particles. Khayyer &
//  Gotoh normalise HL with n0; here c_HL is taken on the initial lattice, as lambda is for the
//  standard form, so that on the lattice <lap x^2> = 2 exactly for both:
//      c_HL = 2d / sum_lattice re / |r_j|     (sum over the lattice points within re).
//  The viscous term keeps the standard Laplacian.
//
//  Example (system/mpsSchemes)
//      pressureLaplacian: standard   # standard | higherOrder | divergenceOfGradient
#include "kernel/weight.hpp"
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace mps
{
enum class PressureLaplacian
{
    standard,
    higherOrder,
    divergenceOfGradient
};

const std::vector<std::string>& pressureLaplacianNames();
PressureLaplacian pressureLaplacian(const std::string& name);

//- c_HL on the lattice of spacing l0 (re in the same unit).
Scalar higherOrderLaplacianFactor(int dimension, Scalar l0, Scalar re);

//- The pair coefficient a(r) of a Laplacian, <lap phi>_i = sum_j (phi_j - phi_i) a(|r_ij|):
//  standard or higherOrder (divergenceOfGradient has none and is taken as standard here).
struct LaplacianCoefficient
{
    PressureLaplacian kind = PressureLaplacian::standard;
    Scalar re = 0;
    Scalar factor = 0;

    Scalar operator()(Scalar r) const
    {
        if (kind == PressureLaplacian::standard)
        {
            return factor * weight(r, re);
        }
        if (r >= re)
        {
            return 0;
        }
        const Scalar rFloor = std::max(r, minimumDistanceRatio * re);
        return factor * re / (rFloor * rFloor * rFloor);
    }
};

LaplacianCoefficient laplacianCoefficient(PressureLaplacian kind, const MpsParameters& parameters);

//- <lap phi>_i with the given coefficient, over every neighbour in the list.
inline Scalar laplacian(std::size_t i, const std::vector<Scalar>& phi,
                        std::span<const Neighbour> neighbours, const LaplacianCoefficient& a)
{
    Scalar sum = 0;
    for (const Neighbour& nb : neighbours)
    {
        sum += (phi[nb.j] - phi[i]) * a(nb.r);
    }
    return sum;
}
} // namespace mps
