#include "neighbors/neighbor_list.hpp"

#include "core/cpu_features.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define TFSPH_LIST_AVX2 1
#else
#define TFSPH_LIST_AVX2 0
#endif

namespace tfsph {

namespace {

#if TFSPH_LIST_AVX2
__attribute__((target("avx2"))) std::uint32_t largest_index_avx2(const std::uint32_t* v, size_t n) {
  __m256i m0 = _mm256_setzero_si256(), m1 = _mm256_setzero_si256();
  size_t k = 0;
  for (; k + 16 <= n; k += 16) {
    m0 = _mm256_max_epu32(m0, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + k)));
    m1 = _mm256_max_epu32(m1, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(v + k + 8)));
  }
  alignas(32) std::uint32_t lane[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(lane), _mm256_max_epu32(m0, m1));
  std::uint32_t largest = 0;
  for (std::uint32_t l : lane) largest = l > largest ? l : largest;
  for (; k < n; ++k) largest = v[k] > largest ? v[k] : largest;
  return largest;
}
#endif

}  // namespace

std::uint32_t largest_neighbor_index(const NeighborList& neighbors) {
#if TFSPH_LIST_AVX2
  if (avx2_loops_allowed()) return largest_index_avx2(neighbors.index.data(), neighbors.index.size());
#endif
  std::uint32_t largest = 0;
  for (std::uint32_t j : neighbors.index) largest = j > largest ? j : largest;
  return largest;
}

}  // namespace tfsph
