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

}  // namespace tfsph
