// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- The one place that owns OpenMP. Loops over particles call parallelFor with a function of the
//  particle index; reductions go through parallelSum/parallelMax, which add fixed-size blocks in
//  a fixed order so that results are bitwise identical whatever the thread count. f(i) never
//  depends on which thread runs it, so the schedule changes the speed, never the result.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include <omp.h>

namespace mps
{
inline int threadCount() { return omp_get_max_threads(); }
inline void setThreadCount(int n) { omp_set_num_threads(n); }

//- How parallelFor hands the indices to the threads.
enum class Schedule
{
    //- Chunks on demand. For particle loops: particles are ordered by cell, so an equal share
    //  of the index range is not an equal share of the work (at L/20 the first half of the
    //  damBreak particles holds about 80 % of the fluid, and most loops work on fluid only).
    dynamic,
    //- Each thread the same contiguous share on every call. For loops of equal cost per index
    //  run many times over the same arrays (the PCG's vectors), which then stay in the cache
    //  of the core that uses them.
    fixed
};

//- Indices per chunk of the dynamic schedule: about 64 chunks a thread, so that the last
//  chunk is a small part of the loop, and at most 256 (a chunk of wall or dummy particles
//  costs a few microseconds, against about 0.1 us to hand it out).
inline std::ptrdiff_t dynamicChunk(std::size_t n)
{
    const std::size_t perThread = n / (64 * static_cast<std::size_t>(threadCount()));
    return static_cast<std::ptrdiff_t>(std::clamp<std::size_t>(perThread, 1, 256));
}

template<class Function>
void parallelFor(std::size_t n, Function&& f, Schedule schedule = Schedule::dynamic)
{
    const auto count = static_cast<std::ptrdiff_t>(n);
    if (schedule == Schedule::fixed)
    {
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < count; ++i)
        {
            f(static_cast<std::size_t>(i));
        }
        return;
    }
    const std::ptrdiff_t chunk = dynamicChunk(n);
#pragma omp parallel for schedule(dynamic, chunk)
    for (std::ptrdiff_t i = 0; i < count; ++i)
    {
        f(static_cast<std::size_t>(i));
    }
}

//- Block size of the deterministic reductions: independent of the thread count on purpose.
inline constexpr std::size_t reductionBlock = 4096;

//- Reduces f(0) .. f(n-1): each block of `block` consecutive indices is combined in order, then
//  the block results in block order. The blocks do not depend on the thread count, so neither
//  does the result (bit for bit). f may also write element i of an output (fused loops).
template<class T, class Function, class Combine>
T parallelReduce(std::size_t n, std::size_t block, T identity, Function&& f, Combine&& combine,
                 Schedule schedule = Schedule::dynamic)
{
    const std::size_t blocks = (n + block - 1) / block;
    // Few blocks (the usual case) live on the stack: a reduction inside an iterative solver
    // then allocates nothing.
    constexpr std::size_t onStack = 64;
    T stackPartial[onStack];
    std::vector<T> heapPartial(blocks > onStack ? blocks : 0);
    T* partial = blocks > onStack ? heapPartial.data() : stackPartial;
    parallelFor(blocks, [&](std::size_t b)
    {
        T value = identity;
        const std::size_t end = std::min(n, (b + 1) * block);
        for (std::size_t i = b * block; i < end; ++i)
        {
            value = combine(value, f(i));
        }
        partial[b] = value;
    }, schedule);
    T total = identity;
    for (std::size_t b = 0; b < blocks; ++b)
    {
        total = combine(total, partial[b]);
    }
    return total;
}

template<class T, class Function, class Combine>
T parallelReduce(std::size_t n, T identity, Function&& f, Combine&& combine)
{
    return parallelReduce(n, reductionBlock, identity, f, combine);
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

//- Two sums computed in one pass.
struct PairSum
{
    double first = 0, second = 0;
};
inline PairSum operator+(const PairSum& a, const PairSum& b)
{
    return {a.first + b.first, a.second + b.second};
}
//- The combine of parallelReduce over PairSum: a lambda, so that the reduction inlines it (a
//  function passed by reference was called per element: 12 % of a step at L/20, in the PCG).
inline constexpr auto addPairSums = [](const PairSum& a, const PairSum& b) { return a + b; };

//- One thread's handle on the team of a parallelTeam region (below).
class TeamMember
{
public:
    explicit TeamMember(std::vector<PairSum>* partials) : partials_(partials) {}

    //- Calls f(i) for i in [0, n), each thread its same static share every time; every thread
    //  waits at the end until all are done.
    template<class Function>
    void forEach(std::size_t n, Function&& f)
    {
        const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp for schedule(static)
        for (std::ptrdiff_t i = 0; i < count; ++i)
        {
            f(static_cast<std::size_t>(i));
        }
    }

    //- Sums f(0) .. f(n-1) over blocks of `block` indices exactly as parallelReduce does (the
    //  same bits); every thread returns the total. At most the team's maxBlocks blocks.
    template<class Function>
    PairSum sum(std::size_t n, std::size_t block, Function&& f)
    {
        // Two buffers in turn: a thread may write the partials of the next sum while another
        // still adds up these; the sum after next is behind a barrier all readers have passed.
        std::vector<PairSum>& partial = partials_[turn_];
        turn_ ^= 1;
        const std::size_t blocks = (n + block - 1) / block;
        forEach(blocks, [&](std::size_t b)
        {
            PairSum value;
            const std::size_t end = std::min(n, (b + 1) * block);
            for (std::size_t i = b * block; i < end; ++i)
            {
                value = value + f(i);
            }
            partial[b] = value;
        });
        PairSum total;
        for (std::size_t b = 0; b < blocks; ++b)
        {
            total = total + partial[b];
        }
        return total;
    }

    //- True on one thread of the team: the one that writes results shared after the region.
    bool first() const { return omp_get_thread_num() == 0; }

private:
    std::vector<PairSum>* partials_;
    int turn_ = 0;
};

//- Runs body(member) on every thread of one parallel region, for a loop of several passes
//  repeated many times (the PCG: three passes an iteration, about 100 iterations a step at
//  L/20). Separate parallelFor calls start and join the threads at every pass, two
//  synchronisations, each a futex wake-up when a thread sleeps (OMP_WAIT_POLICY=PASSIVE);
//  inside one region a pass ends at one barrier. All threads run the same code and take the
//  same decisions, since every thread's sums are the same bits. maxBlocks bounds the blocks of
//  any member.sum in the region.
template<class Body>
void parallelTeam(std::size_t maxBlocks, Body&& body)
{
    std::vector<PairSum> partials[2] = {std::vector<PairSum>(maxBlocks),
                                        std::vector<PairSum>(maxBlocks)};
#pragma omp parallel
    {
        TeamMember member(partials);
        body(member);
    }
}
} // namespace mps
