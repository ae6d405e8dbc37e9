#include "neighbors/active_prefix.hpp"

#include <algorithm>
#include <vector>

#include "core/cpu_features.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#define TFSPH_PREFIX_AVX2 1
#include <immintrin.h>
#else
#define TFSPH_PREFIX_AVX2 0
#endif

namespace tfsph {

namespace {

// The film rule's distance test (film/film_neighbors.hpp), operation for operation.
inline bool inside(const double* xi, const double* xj, double r2) {
  const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
  return dx * dx + dy * dy + dz * dz < r2;
}

// The scalar check of one list: the number inside, and whether the list is already partitioned
// (every candidate before p inside, every one from p on outside).
struct Check {
  size_t in_count = 0;
  bool unchanged = true;
};

Check check_scalar(const double* x, const std::uint32_t* c, size_t begin, size_t count, size_t p, const double* xi,
                   double r2, Check r) {
  for (size_t k = begin; k < count; ++k) {
    const bool in = inside(xi, &x[3 * static_cast<size_t>(c[k])], r2);
    r.in_count += in;
    r.unchanged &= (in == (k < p));
  }
  return r;
}

#if TFSPH_PREFIX_AVX2
// Bit l set when candidate c[k + l] is inside: the same IEEE operations in each lane as inside()
// ((dx dx + dy dy) + dz dz, no FMA), so the same answer.
__attribute__((target("avx2"))) inline int inside_bits(const double* x, const std::uint32_t* c, __m256d cx, __m256d cy,
                                                       __m256d cz, __m256d limit) {
  const __m256i xyz = _mm256_set_epi64x(0, -1, -1, -1);
  const __m256d v0 = _mm256_maskload_pd(x + 3 * static_cast<size_t>(c[0]), xyz);
  const __m256d v1 = _mm256_maskload_pd(x + 3 * static_cast<size_t>(c[1]), xyz);
  const __m256d v2 = _mm256_maskload_pd(x + 3 * static_cast<size_t>(c[2]), xyz);
  const __m256d v3 = _mm256_maskload_pd(x + 3 * static_cast<size_t>(c[3]), xyz);
  const __m256d t0 = _mm256_unpacklo_pd(v0, v1), t1 = _mm256_unpackhi_pd(v0, v1);
  const __m256d t2 = _mm256_unpacklo_pd(v2, v3), t3 = _mm256_unpackhi_pd(v2, v3);
  const __m256d dx = _mm256_sub_pd(_mm256_permute2f128_pd(t0, t2, 0x20), cx);
  const __m256d dy = _mm256_sub_pd(_mm256_permute2f128_pd(t1, t3, 0x20), cy);
  const __m256d dz = _mm256_sub_pd(_mm256_permute2f128_pd(t0, t2, 0x31), cz);
  const __m256d d2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
  return _mm256_movemask_pd(_mm256_cmp_pd(d2, limit, _CMP_LT_OQ));
}

// The check four candidates at a time, in three runs so that no block works out what it expects:
// the blocks before p (all four inside), the one block across p, the blocks after it (none inside).
__attribute__((target("avx2"))) Check check_avx2(const double* x, const std::uint32_t* c, size_t count, size_t p,
                                                 const double* xi, double r2) {
  const __m256d cx = _mm256_set1_pd(xi[0]), cy = _mm256_set1_pd(xi[1]), cz = _mm256_set1_pd(xi[2]);
  const __m256d limit = _mm256_set1_pd(r2);
  Check r;
  int all_in = 0xf, any_in = 0;
  size_t k = 0;
  for (; k + 4 <= p && k + 4 <= count; k += 4) {
    const int bits = inside_bits(x, &c[k], cx, cy, cz, limit);
    r.in_count += static_cast<size_t>(__builtin_popcount(static_cast<unsigned>(bits)));
    all_in &= bits;
  }
  if (k < p && k + 4 <= count) {  // bit l expected set iff k + l < p
    const int bits = inside_bits(x, &c[k], cx, cy, cz, limit);
    r.in_count += static_cast<size_t>(__builtin_popcount(static_cast<unsigned>(bits)));
    r.unchanged = bits == (1 << (p - k)) - 1;
    k += 4;
  }
  for (; k + 4 <= count; k += 4) {
    const int bits = inside_bits(x, &c[k], cx, cy, cz, limit);
    r.in_count += static_cast<size_t>(__builtin_popcount(static_cast<unsigned>(bits)));
    any_in |= bits;
  }
  r.unchanged = r.unchanged && all_in == 0xf && any_in == 0;
  return check_scalar(x, c, k, count, p, xi, r2, r);
}

#endif


}  // namespace

void partition_active(NeighborList& list, const double* x, std::span<const std::uint64_t> ids, double radius) {
  const size_t n = list.n_particles();
  const double r2 = radius * radius;
  // Without a previous partition the whole list is one ascending run.
  const bool fresh = list.active.size() != n || list.active_radius2 != r2;
  list.active.resize(n);
  list.active_radius2 = r2;
#if TFSPH_PREFIX_AVX2
  const bool vector = avx2_loops_allowed();
#endif
  std::vector<char> in;
  std::vector<std::uint32_t> merged;
  for (size_t i = 0; i < n; ++i) {
    // The candidates as 32-bit indices (decoded into the list's scratch, or a wide row itself);
    // the list is rewritten only where the partition changed.
    const std::uint32_t* c = list.of(i).data();
    const size_t count = list.count(i);
    const size_t p = fresh ? count : std::min<size_t>(list.active[i], count);  // a list rebuilt in place
    const double* xi = &x[3 * i];
#if TFSPH_PREFIX_AVX2
    const Check check = vector ? check_avx2(x, c, count, p, xi, r2) : check_scalar(x, c, 0, count, p, xi, r2, Check{});
#else
    const Check check = check_scalar(x, c, 0, count, p, xi, r2, Check{});
#endif
    list.active[i] = static_cast<std::uint32_t>(check.in_count);
    if (check.unchanged) continue;
    // Merge the two ascending runs [0, p) and [p, count) by id, first the candidates inside,
    // then the ones outside.
    in.resize(count);
    for (size_t k = 0; k < count; ++k) in[k] = inside(xi, &x[3 * static_cast<size_t>(c[k])], r2);
    merged.clear();
    for (const char want : {char{1}, char{0}}) {
      size_t a = 0, b = p;
      for (;;) {
        while (a < p && in[a] != want) ++a;
        while (b < count && in[b] != want) ++b;
        if (a < p && b < count) {
          if (ids[c[a]] < ids[c[b]]) merged.push_back(c[a++]);
          else merged.push_back(c[b++]);
        } else if (a < p) {
          merged.push_back(c[a++]);
        } else if (b < count) {
          merged.push_back(c[b++]);
        } else {
          break;
        }
      }
    }
    list.reorder_row(i, merged.data());
  }
  // index_extent: the same candidates as before, reordered, so the builders' value stands.
  if (list.index_extent == 0 && list.total() != 0) list.index_extent = largest_neighbor_index(list) + 1;
}

}  // namespace tfsph
