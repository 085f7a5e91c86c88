// SPDX-License-Identifier: GPL-3.0-or-later
#include "kernel/ReferenceValues.hpp"

#include "kernel/weight.hpp"

#include <cmath>

namespace mps
{
namespace
{
//- Calls f(r) for every lattice point within re of the origin, the origin excluded.
template<class Function>
void forLatticeNeighbours(int dimension, Scalar l0, Scalar re, Function&& f)
{
    const int reach = static_cast<int>(std::ceil(re / l0));
    const int kReach = dimension == 3 ? reach : 0;
    for (int i = -reach; i <= reach; ++i)
    {
        for (int j = -reach; j <= reach; ++j)
        {
            for (int k = -kReach; k <= kReach; ++k)
            {
                if (i == 0 && j == 0 && k == 0)
                {
                    continue;
                }
                const Scalar r = l0 * std::sqrt(Scalar(i * i + j * j + k * k));
                if (r < re)
                {
                    f(r);
                }
            }
        }
    }
}
} // namespace

Scalar latticeNumberDensity(int dimension, Scalar l0, Scalar re)
{
    Scalar n = 0;
    forLatticeNeighbours(dimension, l0, re, [&](Scalar r) { n += weight(r, re); });
    return n;
}

Scalar latticeLambda(int dimension, Scalar l0, Scalar re)
{
    Scalar sumWr2 = 0;
    Scalar sumW = 0;
    forLatticeNeighbours(dimension, l0, re, [&](Scalar r)
    {
        const Scalar w = weight(r, re);
        sumWr2 += w * r * r;
        sumW += w;
    });
    return sumWr2 / sumW;
}

ReferenceValues referenceValues(int dimension, Scalar l0, Scalar reNumberDensity,
                                Scalar reGradient, Scalar reLaplacian)
{
    ReferenceValues values;
    values.n0 = latticeNumberDensity(dimension, l0, reNumberDensity);
    values.n0Gradient = latticeNumberDensity(dimension, l0, reGradient);
    values.n0Laplacian = latticeNumberDensity(dimension, l0, reLaplacian);
    values.lambda = latticeLambda(dimension, l0, reLaplacian);
    return values;
}
} // namespace mps
