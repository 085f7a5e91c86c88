// SPDX-License-Identifier: GPL-3.0-or-later
//- The V-cycle of SmoothedAggregation (smoothedAggregation.hpp): the Chebyshev smoother and the
//  cycle over the levels that smoothedAggregationSetup.cpp builds.
#include "pressure/smoothedAggregation.hpp"

#include "core/Parallel.hpp"
#include "pressure/pairedRowTimes.hpp"

namespace mps
{
//- Chebyshev smoothing of A x = b in D^-1 A over [hi / eigenRatio, hi], hi = 1.1 rho (Saad 2003,
//  Algorithm 12.1, with the Jacobi scaling): x from zero (zeroGuess) or from the x given.
void SmoothedAggregation::smooth(Level& level, bool zeroGuess)
{
    const std::size_t n = static_cast<std::size_t>(level.A->rows());
    const double hi = 1.1 * level.rho, lo = hi / options_.eigenRatio;
    const double theta = 0.5 * (hi + lo), delta = 0.5 * (hi - lo), sigma = theta / delta;
    double rhoOld = 1 / sigma;
    Eigen::VectorXd &x = level.x, &d = level.d;
    const Eigen::VectorXd &b = level.b, &D = level.inverseDiagonal;
    parallelFor(n, [&](std::size_t k)
    {
        const auto i = static_cast<Eigen::Index>(k);
        const double r = zeroGuess ? b[i] : b[i] - pairedRowTimes(*level.A, i, x.data());
        d[i] = D[i] * r / theta;
    });
    if (zeroGuess)
    {
        x = d;
    }
    else
    {
        x += d;
    }
    for (int degree = 1; degree < options_.smootherDegree; ++degree)
    {
        const double rhoNew = 1 / (2 * sigma - rhoOld);
        // r = b - A x needs the whole of x: computed before x changes, into level.r.
        parallelFor(n, [&](std::size_t k)
        {
            const auto i = static_cast<Eigen::Index>(k);
            level.r[i] = D[i] * (b[i] - pairedRowTimes(*level.A, i, x.data()));
        });
        parallelFor(n, [&](std::size_t k)
        {
            const auto i = static_cast<Eigen::Index>(k);
            d[i] = rhoNew * rhoOld * d[i] + 2 * rhoNew / delta * level.r[i];
            x[i] += d[i];
        });
        rhoOld = rhoNew;
    }
}

void SmoothedAggregation::cycle(std::size_t l)
{
    Level& level = levels_[l];
    if (l + 1 == levels_.size())
    {
        if (directCoarse_)
        {
            level.x = coarseFactor_.solve(level.b);
        }
        else
        {
            smooth(level, true);
        }
        return;
    }
    Level& coarse = levels_[l + 1];
    smooth(level, true);
    parallelFor(static_cast<std::size_t>(level.A->rows()), [&](std::size_t k)
    {
        const auto i = static_cast<Eigen::Index>(k);
        level.r[i] = level.b[i] - pairedRowTimes(*level.A, i, level.x.data());
    });
    parallelFor(static_cast<std::size_t>(coarse.A->rows()), [&](std::size_t k)
    {
        const auto I = static_cast<Eigen::Index>(k);
        coarse.b[I] = pairedRowTimes(level.R, I, level.r.data());
    });
    cycle(l + 1);
    parallelFor(static_cast<std::size_t>(level.A->rows()), [&](std::size_t k)
    {
        const auto i = static_cast<Eigen::Index>(k);
        level.x[i] += pairedRowTimes(level.P, i, coarse.x.data());
    });
    smooth(level, false);
}

void SmoothedAggregation::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z)
{
    levels_[0].b = r;
    cycle(0);
    z = levels_[0].x;
}
} // namespace mps
