// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The pressure Poisson equation of MPS (SPEC section 3, step 4; Koshizuka & Oka 1996),
//      <lap P^{n+1}>_i = source_i,
//  written as A P = b with A = -<lap>: for each unknown i (a fluid or first-layer wall particle
//  that is not on the free surface)
//      A_ii = c sum_j w_ij over fluid and wall neighbours j,   A_ij = -c w_ij for unknown j,
//  with c = 2d/(lambda n0_lap) and w at re_lap (or the higher-order Laplacian's c_HL re/r^3,
//  `pressureLaplacian: higherOrder`, higherOrderLaplacian.hpp; or A = G^T G, the divergence of
//  the gradient, `pressureLaplacian: divergenceOfGradient`, divergenceOfGradient.hpp).
//  Free-surface neighbours carry P = 0 (Dirichlet) and so appear on the diagonal only; dummy
//  particles take no part. A is symmetric, and
//  positive definite when every connected group of unknowns touches a Dirichlet particle
//  (see groundIsolatedGroups). The matrix is assembled in parallel straight into compressed
//  rows, with a pattern rebuilt every step because particles move.
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "operators/higherOrderLaplacian.hpp"
#include "operators/pressureGradient.hpp"
#include "particles/Particles.hpp"

#include <Eigen/SparseCore>

#include <cstdint>
#include <vector>

namespace mps
{
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

//- `pressureLaplacian: divergenceOfGradient` (divergenceOfGradient.hpp): the gradient G is
//  built from, the share eps of the standard Laplacian, and the factor of G^T u* in b
//  (rho/dt times the source's relaxation).
struct ProjectionSettings
{
    GradientVariant gradient = GradientVariant::symmetric;
    Scalar stabilization = 0;
    Scalar velocityFactor = 0;
};

class PressurePoissonSystem
{
public:
    //- Numbers the unknowns: particles with isUnknown[i] != 0.
    void setUnknowns(const std::vector<char>& isUnknown);

    //- Assembles A and b; source[i] is the right-hand side of particle i (only unknowns used;
    //  divergenceOfGradient adds velocityFactor G^T u* to it).
    void assemble(const Particles& particles, const NeighbourList& neighbours,
                  const std::vector<Scalar>& source, const MpsParameters& parameters,
                  PressureLaplacian kind = PressureLaplacian::standard,
                  const ProjectionSettings& projection = {});

    //- divergenceOfGradient: u_f -= factor (G P)_f for every fluid particle f, with the G of the
    //  last assembly and the unknowns' pressures P.
    void projectionCorrection(const Eigen::VectorXd& pressure, int dimension, Scalar factor,
                              std::vector<Vector>& velocity) const;
    //- divergenceOfGradient: the G of the last assembly (divergenceOfGradient.hpp).
    const SparseMatrix& projectionGradient() const { return gradient_; }

    const SparseMatrix& matrix() const { return matrix_; }
    const Eigen::VectorXd& rhs() const { return rhs_; }
    std::size_t unknownCount() const { return particleOf_.size(); }

    //- Unknown index of particle i, or -1.
    std::int32_t unknownOf(std::size_t i) const { return unknownOf_[i]; }
    std::size_t particleOf(std::size_t k) const { return particleOf_[k]; }

    //- Pressures of the unknowns gathered from / scattered to the particles.
    void gather(const std::vector<Scalar>& pressure, Eigen::VectorXd& x) const;
    void scatter(const Eigen::VectorXd& x, std::vector<Scalar>& pressure) const;

private:
    //- A from the pair coefficients of a standard or higherOrder Laplacian.
    void assemblePairLaplacian(const Particles& particles, const NeighbourList& neighbours,
                               const std::vector<Scalar>& source, const MpsParameters& parameters,
                               PressureLaplacian kind);
    //- A = G^T G + stabilization A_standard (divergenceOfGradient.cpp).
    void assembleDivergenceOfGradient(const Particles& particles, const NeighbourList& neighbours,
                                      const std::vector<Scalar>& source,
                                      const MpsParameters& parameters,
                                      const ProjectionSettings& projection);

    std::vector<std::int32_t> unknownOf_;
    std::vector<std::uint32_t> particleOf_;
    SparseMatrix matrix_;
    Eigen::VectorXd rhs_;
    SparseMatrix gradient_;                 // divergenceOfGradient: G
    std::vector<std::uint32_t> fluidOfRow_; // G's rows d a .. d a + d - 1: fluid particle a
};
} // namespace mps
