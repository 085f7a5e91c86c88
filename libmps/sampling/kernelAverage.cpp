// SPDX-License-Identifier: GPL-3.0-or-later
#include "sampling/kernelAverage.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <limits>

namespace mps
{
double kernelAverage(const Particles& particles, const std::vector<Scalar>& field,
                     const Vector& x, double re, Interpolation interpolation)
{
    const int d = particles.dimension;
    const int m = d + 1;
    Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    double weightSum = 0;
    double weighted = 0;
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    int count = 0;
    for (std::size_t j = 0; j < particles.size(); ++j)
    {
        if (particles.type[j] == ParticleType::dummy)
        {
            continue;
        }
        const Vector offset = particles.position[j] - x;
        const double r = offset.norm();
        if (!(r < re))
        {
            continue;
        }
        const double w = (1 - r / re) * (1 - r / re);
        const double p = field[j];
        weightSum += w;
        weighted += w * p;
        low = std::min(low, p);
        high = std::max(high, p);
        ++count;
        //- Offsets in units of re keep the normal matrix well scaled at any spacing.
        Eigen::Vector4d basis(1, offset[0] / re, offset[1] / re, offset[2] / re);
        normal.topLeftCorner(m, m) += w * basis.head(m) * basis.head(m).transpose();
        rhs.head(m) += w * p * basis.head(m);
    }
    if (count == 0 || weightSum <= 0)
    {
        return 0;
    }
    const double shepard = weighted / weightSum;
    if (interpolation == Interpolation::shepard || count < 2 * m)
    {
        return shepard;
    }
    const Eigen::MatrixXd a = normal.topLeftCorner(m, m);
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(a);
    if (ldlt.info() != Eigen::Success || ldlt.rcond() < 1.0e-6)
    {
        return shepard;
    }
    const Eigen::VectorXd coefficients = ldlt.solve(rhs.head(m));
    return std::clamp(coefficients[0], low, high);
}
} // namespace mps
