// SPDX-License-Identifier: GPL-3.0-or-later
// Built with -ffp-contract=off (libmps/CMakeLists.txt): a fused multiply-add in one version and
// not in the other would give different distances.
#include "neighbour/neighboursInReach.hpp"

#include <cmath>
#include <limits>

#if defined(__x86_64__)
#include <immintrin.h>
#define MPS_HAS_AVX512_PATH 1
#endif

namespace mps
{
static_assert(sizeof(Vector) == 3 * sizeof(Scalar), "positions are packed x, y, z triples");
static_assert(sizeof(Neighbour) == 2 * sizeof(std::uint64_t), "{j, padding, r}");

Neighbour* neighboursInReachPortable(const Vector* x, std::uint32_t i, Scalar radius2,
                                     const CandidateRuns& runs, Neighbour* out)
{
    Neighbour* const rowBegin = out;
    const Vector xi = x[i];
    for (int k = 0; k < runs.count; ++k)
    {
        // Every candidate is written and the end moves on only for a neighbour: no branch to
        // mispredict on the one in three candidates that is in reach. The entry holds r^2
        // until the row is complete.
        for (const std::uint32_t* p = runs.run[k].first; p < runs.run[k].last; ++p)
        {
            const std::uint32_t j = *p;
            const Vector d = x[j] - xi;
            const Scalar r2 = (d[0] * d[0] + d[1] * d[1]) + d[2] * d[2];
            *out = {j, r2};
            out += (r2 < radius2) & (j != i);
        }
    }
    for (Neighbour* e = rowBegin; e < out; ++e)
    {
        e->r = std::sqrt(e->r);
    }
    return out;
}

#if MPS_HAS_AVX512_PATH
namespace
{
// The zero-masked forms of some intrinsics below, with every lane on: their unmasked forms
// start from _mm512_undefined, on which GCC 12 warns (its bug 105593).
constexpr __mmask8 allLanes = 0xFF;
} // namespace

__attribute__((target("avx512f"))) Neighbour*
neighboursInReachAvx512(const Vector* x, std::uint32_t i, Scalar radius2,
                        const CandidateRuns& runs, Neighbour* out)
{
    const double* const base = x->data(); // x[j][d] at base[3 j + d]
    const __m512d xi = _mm512_set1_pd(x[i][0]);
    const __m512d yi = _mm512_set1_pd(x[i][1]);
    const __m512d zi = _mm512_set1_pd(x[i][2]);
    const __m512d reach2 = _mm512_set1_pd(radius2);
    const __m512i self = _mm512_set1_epi32(static_cast<int>(i));
    // {j, r} entries from the eight j (as 64-bit words, padding 0) and the eight r.
    const __m512i firstFour = _mm512_set_epi64(11, 3, 10, 2, 9, 1, 8, 0);
    const __m512i lastFour = _mm512_set_epi64(15, 7, 14, 6, 13, 5, 12, 4);
    for (int k = 0; k < runs.count; ++k)
    {
        const std::uint32_t* const last = runs.run[k].last;
        // Runs are short (a row of five cells, about six candidates): the last group of a run,
        // often its only one, is masked rather than finished one by one.
        for (const std::uint32_t* p = runs.run[k].first; p < last; p += 8)
        {
            const std::ptrdiff_t left = last - p;
            const __mmask16 lanes = left >= 8 ? 0xFF : static_cast<__mmask16>((1u << left) - 1);
            const __m512i j = _mm512_maskz_loadu_epi32(lanes, p);
            const auto lanes8 = static_cast<__mmask8>(lanes);
            // Gathered by index: reading consecutive candidates (most runs) as one block and
            // sorting it into lanes measured no faster.
            const __m256i offset = _mm512_maskz_extracti64x4_epi64(
                allLanes, _mm512_mullo_epi32(j, _mm512_set1_epi32(3)), 0);
            const __m512d zero = _mm512_setzero_pd();
            const __m512d dx = _mm512_sub_pd(
                _mm512_mask_i32gather_pd(zero, lanes8, offset, base, 8), xi);
            const __m512d dy = _mm512_sub_pd(
                _mm512_mask_i32gather_pd(zero, lanes8, offset, base + 1, 8), yi);
            const __m512d dz = _mm512_sub_pd(
                _mm512_mask_i32gather_pd(zero, lanes8, offset, base + 2, 8), zi);
            const __m512d r2 = _mm512_add_pd(
                _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
            const auto other = static_cast<__mmask8>(_mm512_mask_cmpneq_epi32_mask(lanes, j, self));
            const __mmask8 near = _mm512_mask_cmp_pd_mask(other, r2, reach2, _CMP_LT_OQ);
            const __m512i jNear = _mm512_maskz_cvtepu32_epi64(
                allLanes,
                _mm512_maskz_extracti64x4_epi64(allLanes, _mm512_maskz_compress_epi32(near, j), 0));
            // One square root for the group: taking them once a row, eight entries at a time,
            // measured no faster.
            const __m512i rNear = _mm512_castpd_si512(
                _mm512_maskz_sqrt_pd(allLanes, _mm512_maskz_compress_pd(near, r2)));
            _mm512_storeu_si512(out, _mm512_permutex2var_epi64(jNear, firstFour, rNear));
            _mm512_storeu_si512(out + 4, _mm512_permutex2var_epi64(jNear, lastFour, rNear));
            out += __builtin_popcount(near);
        }
    }
    return out;
}

bool avx512Available()
{
    return __builtin_cpu_supports("avx512f");
}
#else
Neighbour* neighboursInReachAvx512(const Vector* x, std::uint32_t i, Scalar radius2,
                                   const CandidateRuns& runs, Neighbour* out)
{
    return neighboursInReachPortable(x, i, radius2, runs, out);
}

bool avx512Available()
{
    return false;
}
#endif

NeighboursInReach fastestNeighboursInReach(std::size_t particles)
{
    static const bool vector = avx512Available();
    // The vector version gathers x[j] at the 32-bit offset 3 j.
    constexpr std::size_t mostForVector = std::numeric_limits<std::int32_t>::max() / 3;
    return vector && particles <= mostForVector ? neighboursInReachAvx512
                                                : neighboursInReachPortable;
}
} // namespace mps
