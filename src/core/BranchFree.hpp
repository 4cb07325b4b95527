#pragma once
// Selections on doubles without a branch, for the pair loops and the
// multigrid setup, where a comparison's outcome is random from one pair to
// the next in a flowing particle cloud and a branch on it is mispredicted
// (about 15-20 cycles each time).  GCC compiles std::max and a ternary on
// doubles into compare-and-jump here (-O3, x86-64 baseline), so on x86-64
// these are spelled with SSE2's maxsd and compare masks; elsewhere the plain
// forms stand in.  Each returns exactly the value its plain form returns.
#include "core/Types.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace isph::branchFree
{

// max(x, floor); floor when x is NaN.
inline scalar atLeast(scalar x, scalar floor)
{
#if defined(__SSE2__)
    return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(x), _mm_set_sd(floor)));
#else
    return x > floor ? x : floor;
#endif
}

// x < limit ? a : b.
inline scalar selectBelow(scalar x, scalar limit, scalar a, scalar b)
{
#if defined(__SSE2__)
    const __m128d mask = _mm_cmplt_sd(_mm_set_sd(x), _mm_set_sd(limit));
    return _mm_cvtsd_f64(
        _mm_or_pd(_mm_and_pd(mask, _mm_set_sd(a)), _mm_andnot_pd(mask, _mm_set_sd(b))));
#else
    return x < limit ? a : b;
#endif
}

// condition ? a : b, the condition already computed (an integer select on
// the bits).
inline scalar select(bool condition, scalar a, scalar b)
{
#if defined(__SSE2__)
    const __m128i all = _mm_set1_epi64x(-static_cast<long long>(condition));
    const __m128d mask = _mm_castsi128_pd(all);
    return _mm_cvtsd_f64(
        _mm_or_pd(_mm_and_pd(mask, _mm_set_sd(a)), _mm_andnot_pd(mask, _mm_set_sd(b))));
#else
    return condition ? a : b;
#endif
}

} // namespace isph::branchFree
