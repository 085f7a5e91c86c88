// SPDX-License-Identifier: GPL-3.0-or-later
#include "operators/higherOrderLaplacian.hpp"

#include <algorithm>
#include <cmath>

namespace mps
{
const std::vector<std::string>& pressureLaplacianNames()
{
    static const std::vector<std::string> names{"standard", "higherOrder",
                                                "divergenceOfGradient"};
    return names;
}

PressureLaplacian pressureLaplacian(const std::string& name)
{
    if (name == "divergenceOfGradient")
    {
        return PressureLaplacian::divergenceOfGradient;
    }
    return name == "higherOrder" ? PressureLaplacian::higherOrder : PressureLaplacian::standard;
}

Scalar higherOrderLaplacianFactor(int dimension, Scalar l0, Scalar re)
{
    const int reach = static_cast<int>(std::ceil(re / l0));
    const int kReach = dimension == 3 ? reach : 0;
    Scalar sum = 0;
    for (int i = -reach; i <= reach; ++i)
    {
        for (int j = -reach; j <= reach; ++j)
        {
            for (int k = -kReach; k <= kReach; ++k)
            {
                const Scalar r = l0 * std::sqrt(Scalar(i * i + j * j + k * k));
                if (r > 0 && r < re)
                {
                    sum += re / r;
                }
            }
        }
    }
    return 2.0 * dimension / sum;
}

LaplacianCoefficient laplacianCoefficient(PressureLaplacian kind, const MpsParameters& parameters)
{
    if (kind == PressureLaplacian::divergenceOfGradient)
    {
        kind = PressureLaplacian::standard; // no pair coefficient of its own
    }
    const Scalar re = parameters.reLaplacian;
    const Scalar factor =
        kind == PressureLaplacian::standard
            ? parameters.laplacianFactor()
            : higherOrderLaplacianFactor(parameters.dimension, parameters.l0, re);
    return {kind, re, factor};
}
} // namespace mps
