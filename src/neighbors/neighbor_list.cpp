#include "neighbors/neighbor_list.hpp"

#include <algorithm>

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
// Eight entries per vpmovzxwd + vpaddd, 32 per iteration (the film passes decode every list they
// loop over, ~110 entries at radius 6). Whole groups of 32 only: `delta` holds kDeltaPad spare
// entries at its end and the scratch as many beyond the longest row, so the last partial group
// reads and writes inside both.
__attribute__((target("avx2"))) void decode_avx2(std::uint32_t base, const std::uint16_t* d, size_t n,
                                                 std::uint32_t* out) {
  const __m256i b = _mm256_set1_epi32(static_cast<int>(base));
  for (size_t k = 0; k < n; k += 32) {
    const __m128i* in = reinterpret_cast<const __m128i*>(d + k);
    __m256i* o = reinterpret_cast<__m256i*>(out + k);
    for (int q = 0; q < 4; ++q)  // vpmovzxwd from memory, vpaddd, store
      _mm256_storeu_si256(o + q, _mm256_add_epi32(_mm256_cvtepu16_epi32(_mm_loadu_si128(in + q)), b));
  }
}
#endif

void decode_scalar(std::uint32_t base, const std::uint16_t* d, size_t n, std::uint32_t* out) {
  for (size_t k = 0; k < n; ++k) out[k] = base + d[k];
}

// The decoder is chosen on the first call (no CPU check per list afterwards).
void decode_first(std::uint32_t base, const std::uint16_t* d, size_t n, std::uint32_t* out) {
#if TFSPH_LIST_AVX2
  detail::decode_neighbor_deltas = avx2_loops_allowed() ? decode_avx2 : decode_scalar;
#else
  detail::decode_neighbor_deltas = decode_scalar;
#endif
  detail::decode_neighbor_deltas(base, d, n, out);
}

struct RowRange {
  std::uint32_t smallest = 0, largest = 0;
};

RowRange range_of(const std::uint32_t* c, size_t n) {
  RowRange r;
  if (n == 0) return r;
  r.smallest = r.largest = c[0];
  for (size_t k = 1; k < n; ++k) {
    r.smallest = std::min(r.smallest, c[k]);
    r.largest = std::max(r.largest, c[k]);
  }
  return r;
}

}  // namespace

namespace detail {
void (*decode_neighbor_deltas)(std::uint32_t, const std::uint16_t*, size_t, std::uint32_t*) = decode_first;
}  // namespace detail

void NeighborList::set_row(size_t row, const std::uint32_t* c, size_t n) {
  if (offset[row + 1] - offset[row] != n) throw std::logic_error("NeighborList::set_row: row size differs");
  const RowRange r = range_of(c, n);
  if (r.largest >= kWideFlag) throw std::length_error("NeighborList: a local particle index is 2^31 or more");
  if (n > 0) index_extent = std::max(index_extent, r.largest + 1);
  if (scratch_.size() < n + kDeltaPad) scratch_.resize(n + kDeltaPad);
  std::uint16_t* d = delta.data() + offset[row];
  if (r.largest - r.smallest > kMaxDelta) {
    if (wide.size() >= kWideFlag) throw std::length_error("NeighborList: more than 2^31 wide entries");
    base[row] = kWideFlag | static_cast<std::uint32_t>(wide.size());
    wide.insert(wide.end(), c, c + n);
    std::fill(d, d + n, std::uint16_t{0});
    return;
  }
  base[row] = r.smallest;
  for (size_t k = 0; k < n; ++k) d[k] = static_cast<std::uint16_t>(c[k] - r.smallest);
}

void NeighborList::append_row(const std::uint32_t* c, size_t n) {
  if (offset.empty()) offset.push_back(0);
  const size_t row = offset.size() - 1;
  check_neighbor_total(static_cast<std::uint64_t>(offset.back()) + n, row + 1, "neighbour list");
  offset.push_back(static_cast<std::uint32_t>(offset.back() + n));
  base.push_back(0);
  delta.resize(offset.back() + kDeltaPad);
  set_row(row, c, n);
}

void NeighborList::reorder_row(size_t i, const std::uint32_t* c) {
  const size_t n = count(i);
  const std::uint32_t b = base[i];
  if (b & kWideFlag) {
    std::uint32_t* w = wide.data() + (b & ~kWideFlag);
    if (w != c) std::copy(c, c + n, w);
    return;
  }
  std::uint16_t* d = delta.data() + offset[i];
  for (size_t k = 0; k < n; ++k) d[k] = static_cast<std::uint16_t>(c[k] - b);
}

void NeighborList::decode(size_t i, std::vector<std::uint32_t>& out) const {
  const size_t n = count(i);
  out.resize(n);
  const std::uint32_t b = base[i];
  if (b & kWideFlag) {
    const std::uint32_t* w = wide.data() + (b & ~kWideFlag);
    std::copy(w, w + n, out.begin());
  } else {
    decode_scalar(b, delta.data() + offset[i], n, out.data());  // `out` has no padding: exact length
  }
}

NeighborList NeighborList::from_csr(std::span<const std::uint32_t> offsets, std::span<const std::uint32_t> indices) {
  NeighborList list;
  if (offsets.empty()) return list;
  if (offsets[0] != 0 || offsets.back() != indices.size())
    throw std::logic_error("NeighborList::from_csr: offsets do not cover the indices");
  list.offset.assign(offsets.begin(), offsets.end());
  const size_t n = offsets.size() - 1;
  list.base.assign(n, 0);
  list.scratch_.resize(kDeltaPad);
  list.delta.resize(indices.size() + kDeltaPad);
  for (size_t i = 0; i < n; ++i) {
    if (offsets[i + 1] < offsets[i]) throw std::logic_error("NeighborList::from_csr: offsets decrease");
    list.set_row(i, indices.data() + offsets[i], offsets[i + 1] - offsets[i]);
  }
  return list;
}

void NeighborList::to_csr(std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& indices) const {
  offsets = offset;
  if (offsets.empty()) offsets.push_back(0);
  indices.resize(total());
  for (size_t i = 0; i < n_particles(); ++i) {
    const std::span<const std::uint32_t> row = of(i);
    std::copy(row.begin(), row.end(), indices.begin() + offset[i]);
  }
}

std::uint32_t largest_neighbor_index(const NeighborList& neighbors) {
  std::uint32_t largest = 0;
  for (size_t i = 0; i < neighbors.n_particles(); ++i)
    for (std::uint32_t j : neighbors.of(i)) largest = j > largest ? j : largest;
  return largest;
}

}  // namespace tfsph
