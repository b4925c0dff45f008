// The instruction set of the few hot loops that are compiled twice: for the
// x86-64 baseline (SSE2) and for AVX2, chosen when they run. Both versions
// are the same source and give bit-identical results: the AVX2 one is built
// with target("avx2") only, which has no fused multiply-add, so every
// floating-point operation rounds as in the baseline (docs/performance.md).
#pragma once

// RICE_SIMD_TARGET_AVX2 marks a function to compile for AVX2; empty where the
// compiler or the architecture has no such target (then use_avx2() is false).
#if defined(__x86_64__) && defined(__GNUC__)
#define RICE_SIMD_HAVE_AVX2_TARGET 1
#define RICE_SIMD_TARGET_AVX2 __attribute__((target("avx2")))
#else
#define RICE_SIMD_HAVE_AVX2_TARGET 0
#define RICE_SIMD_TARGET_AVX2
#endif
// A shared body, inlined into each version (so each is compiled for its target).
#define RICE_SIMD_INLINE inline __attribute__((always_inline))

namespace rice {

// Whether the CPU runs AVX2 (false where this build has no AVX2 versions).
bool cpu_has_avx2();

// Whether the hot loops take their AVX2 versions: cpu_has_avx2(), unless the
// environment variable RICE_SIMD is "baseline" (read at each call, so a test
// or a user can rule the AVX2 versions out).
bool use_avx2();

}  // namespace rice
