// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Description
//  The sub-particle-scale (SPS) turbulence model of Gotoh, Shibahara & Sakai (2001, "Sub-
//  particle-scale turbulence model for the MPS method - Lagrangian flow model for hydraulic
//  engineering", Comput. Fluid Dyn. J. 9(4)): the eddy viscosity of Smagorinsky (1963) over
//  the particle spacing, added to nu in step 1's viscous term,
//      nu_t,i = (Cs l0)^2 |S_i|,   |S| = sqrt(2 S:S),   S = (D + D^T) / 2,
//      D_i = d/n0 sum_j (u_j - u_i) (r_j - r_i)^T w(|r_ij|) / |r_ij|^2   (re = re_grad),
//  the MPS gradient of the velocity (exact for a linear field on a lattice; wall and dummy
//  particles count with their zero velocity, so the shear against a wall makes eddy viscosity
//  there). The viscous term becomes
//      <div (nu_eff grad u)>_i = 2d / (lambda n0_lap) sum_j nu_ij (u_j - u_i) w(|r_ij|),
//      nu_ij = nu + (nu_t,i + nu_t,j) / 2   (nu_t,j = nu_t,i for a wall or dummy j),
//  symmetric in i and j, so the pairs of fluid particles exchange momentum and keep its sum.
//  Cs: 0.1 to 0.2 in the literature (Lilly 1967: 0.17 for isotropic turbulence; Dalrymple &
//  Rogers 2006, SPH with SPS: 0.12, this model's default).
//
//  Example (system/mpsSchemes; absent: no eddy viscosity)
//      subParticleScale:
//          smagorinskyConstant: 0.12
#include "neighbour/NeighbourList.hpp"
#include "operators/MpsParameters.hpp"
#include "particles/Particles.hpp"

#include <span>
#include <vector>

namespace mps
{
struct SubParticleScaleSettings
{
    bool enabled = false;
    Scalar smagorinskyConstant = 0.12; // Cs
};

//- |S| = sqrt(2 S:S) of particle i's velocity gradient over its pairs within re_grad.
Scalar strainRateMagnitude(std::size_t i, const Particles& particles,
                           std::span<const Neighbour> neighbours, const MpsParameters& parameters);

//- nu_t of every particle with isFluid (0 for the others), over the pairs in neighbours.
void eddyViscosity(const SubParticleScaleSettings& settings, const Particles& particles,
                   const NeighbourList& neighbours, const std::vector<char>& isFluid,
                   const MpsParameters& parameters, std::vector<Scalar>& nuT);

//- <div (nu_eff grad u)>_i of fluid particle i with nu_ij = nu + (nu_t,i + nu_t,j) / 2.
Vector turbulentViscousAcceleration(std::size_t i, const Particles& particles,
                                    std::span<const Neighbour> neighbours,
                                    const std::vector<char>& isFluid,
                                    const std::vector<Scalar>& nuT,
                                    const MpsParameters& parameters);
} // namespace mps
