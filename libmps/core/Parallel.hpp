// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- The one place that owns OpenMP. Loops over particles call parallelFor with a function of the
//  particle index; reductions go through parallelSum/parallelMax, which add fixed-size blocks in
//  a fixed order so that results are bitwise identical whatever the thread count.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include <omp.h>

namespace mps
{
inline int threadCount() { return omp_get_max_threads(); }
inline void setThreadCount(int n) { omp_set_num_threads(n); }

template<class Function>
void parallelFor(std::size_t n, Function&& f)
{
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < count; ++i)
    {
        f(static_cast<std::size_t>(i));
    }
}

//- Block size of the deterministic reductions: independent of the thread count on purpose.
inline constexpr std::size_t reductionBlock = 4096;

template<class T, class Function, class Combine>
T parallelReduce(std::size_t n, T identity, Function&& f, Combine&& combine)
{
    const std::size_t blocks = (n + reductionBlock - 1) / reductionBlock;
    std::vector<T> partial(blocks, identity);
    parallelFor(blocks, [&](std::size_t b)
    {
        T value = identity;
        const std::size_t end = std::min(n, (b + 1) * reductionBlock);
        for (std::size_t i = b * reductionBlock; i < end; ++i)
        {
            value = combine(value, f(i));
        }
        partial[b] = value;
    });
    T total = identity;
    for (const T& value : partial)
    {
        total = combine(total, value);
    }
    return total;
}

template<class Function>
double parallelSum(std::size_t n, Function&& f)
{
    return parallelReduce(n, 0.0, f, [](double a, double b) { return a + b; });
}

template<class Function>
double parallelMax(std::size_t n, Function&& f)
{
    return parallelReduce(n, -std::numeric_limits<double>::infinity(), f,
                          [](double a, double b) { return std::max(a, b); });
}
} // namespace mps
