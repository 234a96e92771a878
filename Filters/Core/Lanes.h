#ifndef vesselmorph_Lanes_h
#define vesselmorph_Lanes_h

#include <cmath>

namespace vesselmorph
{
/**
 * Four doubles, one in each lane of a GCC vector, for kernels compiled (on x86-64 with GCC) for
 * any processor, in two SSE2 halves, and for AVX, in one register: VESSELMORPH_AVX_CLONES, and
 * the library picks the form the processor runs when it loads. The same operations in the same
 * order either way (no fused multiply-adds): the same bits. Clang, which the sanitizer build
 * uses, compiles only the first, so that the tests there check it. The files that use these
 * vectors are compiled with -fno-math-errno (square roots in lanes) and -Wno-psabi (the helpers
 * that return them are internal: no ABI to keep).
 */
using Lanes = double __attribute__((vector_size(4 * sizeof(double))));
/** A comparison of Lanes: -1 in a lane where it holds, else 0. */
using LaneMask = long long __attribute__((vector_size(4 * sizeof(long long))));

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define VESSELMORPH_AVX_CLONES __attribute__((target_clones("avx", "default")))
#else
#define VESSELMORPH_AVX_CLONES
#endif

__attribute__((always_inline)) inline Lanes allLanes(double x) { return Lanes{ x, x, x, x }; }
// (std::max and std::min lane by lane, the choices std::clamp makes)
__attribute__((always_inline)) inline Lanes lanesMax(Lanes a, Lanes b) { return a < b ? b : a; }
__attribute__((always_inline)) inline Lanes lanesMin(Lanes a, Lanes b) { return b < a ? b : a; }
__attribute__((always_inline)) inline Lanes lanesSqrt(Lanes v)
{
  return Lanes{ std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3]) };
}
__attribute__((always_inline)) inline bool anyLane(LaneMask m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }
}

#endif
