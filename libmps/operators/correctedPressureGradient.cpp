// SPDX-License-Identifier: GPL-3.0-or-later
#include "operators/correctedPressureGradient.hpp"

#include "core/optionByName.hpp"
#include "kernel/weight.hpp"
#include "operators/pressureGradient.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>

namespace mps
{
const std::vector<std::string>& correctedRepulsionNames()
{
    static const std::vector<std::string> names{"pMin", "none"};
    return names;
}

CorrectedRepulsion correctedRepulsion(const std::string& name)
{
    return optionByName<CorrectedRepulsion>(correctedRepulsionNames(), name);
}

bool invertibleMoment(Eigen::Matrix3d& moment, int dimension)
{
    if (dimension == 2)
    {
        moment(2, 2) = 1; // no z: keep the matrix invertible without touching x-y
    }
    const Scalar fullEigenvalue = Scalar(1) / dimension;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(moment, Eigen::EigenvaluesOnly); // closed form for 3x3: cheap
    return eigen.eigenvalues().minCoeff() >= correctedGradientMinEigenvalueRatio * fullEigenvalue;
}

Vector correctedPressureGradient(std::size_t i, const Particles& particles,
                                 std::span<const Neighbour> neighbours,
                                 const MpsParameters& parameters, CorrectedFit fit,
                                 CorrectedRepulsion repulsion)
{
    const Scalar re = parameters.reGradient;
    const std::vector<Scalar>& p = particles.pressure;
    const Vector xi = particles.position[i];
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
    Vector sum = Vector::Zero();
    Vector asymmetry = Vector::Zero();
    Scalar pMin = p[i];
    const bool fluidOnly = fit == CorrectedFit::fluid;
    for (const Neighbour& nb : neighbours)
    {
        const ParticleType type = particles.type[nb.j];
        if (nb.r >= re || (!fluidOnly && type == ParticleType::dummy) ||
            nb.r < minimumDistanceRatio * re)
        {
            continue;
        }
        const Vector rij = particles.position[nb.j] - xi;
        const Scalar w = weight(nb.r, re) / (nb.r * nb.r);
        // fluid fit: the repulsion sees the whole wall, dummies included, so that it vanishes
        // on a lattice next to a wall as it does inside; dummies carry no pressure of their own.
        asymmetry += w * rij;
        if (type == ParticleType::dummy)
        {
            continue;
        }
        pMin = std::min(pMin, p[nb.j]);
        if (fluidOnly && type == ParticleType::wall)
        {
            continue;
        }
        moment += w * rij * rij.transpose();
        sum += (p[nb.j] - p[i]) * w * rij;
    }
    const Scalar n0 = parameters.reference.n0Gradient;
    moment /= n0;
    sum /= n0;
    if (!invertibleMoment(moment, parameters.dimension))
    {
        return pressureGradient(i, particles, neighbours, parameters, GradientVariant::pMin);
    }
    // Eq. (7) = d/n0 sum (P_j - P_i) w r/r^2 + (P_i - Pmin_i) d/n0 sum w r/r^2: the first part
    // is the (here corrected) gradient, the second a repulsion from crowded sides that keeps
    // pairs apart; it vanishes on a regular lattice and is kept.
    const Vector fitted = moment.ldlt().solve(sum);
    if (repulsion == CorrectedRepulsion::none)
    {
        return fitted;
    }
    return fitted + (p[i] - pMin) * parameters.dimension / n0 * asymmetry;
}
} // namespace mps
