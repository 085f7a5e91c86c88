// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Points on a lattice of spacing l0, nx by ny by nz (nz = 1: the plane z = 0), each moved by up
//  to jitter along every axis (seeded): the clouds the neighbour-search tests search.
#include "core/Types.hpp"

#include <random>
#include <vector>

namespace mps::test
{
inline std::vector<Vector> jitteredLattice(int nx, int ny, int nz, double l0, double jitter,
                                           unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> move(-jitter, jitter);
    std::vector<Vector> x;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
            {
                x.emplace_back(i * l0 + move(random), j * l0 + move(random),
                               nz > 1 ? k * l0 + move(random) : 0.0);
            }
    return x;
}
} // namespace mps::test
