#pragma once
// Whether hand-vectorised AVX2 loops may run: the CPU has AVX2 and TFSPH_FILM_SIMD=0 is not set
// in the environment (benchmarks and A/B runs compare the two that way; results are bitwise the
// same). Read once per process.
#include <cstdlib>

namespace tfsph {

inline bool avx2_loops_allowed() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool allowed = [] {
    const char* env = std::getenv("TFSPH_FILM_SIMD");
    return __builtin_cpu_supports("avx2") && !(env && env[0] == '0');
  }();
  return allowed;
#else
  return false;
#endif
}

// Whether those loops may also be compiled for AVX-512VL (the same 256-bit operations, with 32
// vector registers instead of 16, so the long block loops keep their sums in registers): the CPU
// has AVX-512F and VL, the AVX2 loops are allowed, and TFSPH_FILM_SIMD=2 (AVX2 only) is not set.
// Results are bitwise those of the AVX2 and scalar loops.
inline bool avx512_loops_allowed() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool allowed = [] {
    const char* env = std::getenv("TFSPH_FILM_SIMD");
    return avx2_loops_allowed() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
           !(env && env[0] == '2');
  }();
  return allowed;
#else
  return false;
#endif
}

}  // namespace tfsph
