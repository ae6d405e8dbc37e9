#pragma once
// AVX2 building blocks for the film passes' neighbour loops: four candidates j of one particle i
// at a time. Every per-pair quantity is computed with the same IEEE operations, in the same order,
// as the scalar code (no FMA: the build uses -ffp-contract=off and the intrinsics never fuse), and
// the per-particle sums still add the pair terms one by one in neighbour-list order, so results
// are bitwise those of the scalar loops. Compiled for AVX2 by function attribute and chosen at run
// time (have_avx2()), so the binary still runs on CPUs without it.
#include <cstddef>
#include <cstdint>

#include "core/cpu_features.hpp"
#include "neighbors/neighbor_list.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#define TFSPH_FILM_SIMD 1
#include <immintrin.h>
#define TFSPH_AVX2 __attribute__((target("avx2")))
// A block loop written once (TFSPH_BLOCK_BODY) and compiled twice, into a TFSPH_AVX2 and a
// TFSPH_AVX512 wrapper: the same intrinsics, so the same IEEE operations; the AVX-512VL build
// only has 32 registers to keep them in (have_avx512() picks it at run time).
#define TFSPH_AVX512 __attribute__((target("avx2,avx512f,avx512vl")))
#define TFSPH_BLOCK_BODY __attribute__((target("avx2"), always_inline)) inline
// The two builds of a block loop NAME##_body(ARGS) with parameters (PARAMS), both in parentheses:
// NAME##_avx2 and NAME##_avx512 ...
#define TFSPH_BLOCK_LOOP_BUILDS(name, params, args)                    \
  TFSPH_AVX2 size_t name##_avx2 params { return name##_body args; }    \
  TFSPH_AVX512 size_t name##_avx512 params { return name##_body args; }
// ... and NAME itself, which picks one at run time (have_avx512()).
#define TFSPH_BLOCK_LOOP(name, params, args)    \
  TFSPH_BLOCK_LOOP_BUILDS(name, params, args)   \
  size_t name params { return simd::have_avx512() ? name##_avx512 args : name##_avx2 args; }
#else
#define TFSPH_FILM_SIMD 0
#endif

namespace tfsph::simd {

#if TFSPH_FILM_SIMD

// Whether the AVX2 loops run: allowed (core/cpu_features.hpp) and no test turned them off.
inline bool& avx2_enabled() {
  static bool enabled = avx2_loops_allowed();
  return enabled;
}
inline bool have_avx2() { return avx2_enabled(); }
// Whether the block loops run in their AVX-512VL build (core/cpu_features.hpp; tests turn it off
// to check the AVX2 build too).
inline bool& avx512_enabled() {
  static bool enabled = avx512_loops_allowed();
  return enabled;
}
inline bool have_avx512() { return avx2_enabled() && avx512_enabled(); }

// Four candidates j of particle i after the film rule (film_neighbors.hpp).
struct Block {
  const std::uint32_t* j;  // the four local indices
  __m256d xj[3];           // x_j
  __m256d r[3];            // r_ij = x_i − x_j (valid where the bit is set)
  __m256d nj[3];           // n_j
  int bits;                // bit l set: candidate l is a film neighbour of i
};

// Broadcast values of particle i and of the rule. `inside`: every candidate handed to film_block is
// known to pass the distance test (the list's active prefix at this support, prefix_is_exact), so
// only the normal test runs.
struct Centre {
  __m256d x[3], n[3], support2, min_dot;
  bool inside = false;
};

// Whether neighbors.within(i, support) is exactly the candidates with |x_j − x_i|² < H² at the
// current positions: the list is partitioned at this support (neighbors/active_prefix.hpp uses the
// rule's test, operation for operation) and, as the engine guarantees and within() already needs,
// re-partitioned whenever the positions moved.
inline bool prefix_is_exact(const NeighborList& neighbors, double support) {
  return !neighbors.active.empty() && neighbors.active_radius2 == support * support;
}

TFSPH_AVX2 inline void load_centre(const double* xi, const double* ni, double support, double min_normal_dot, Centre& c) {
  for (int k = 0; k < 3; ++k) {
    c.x[k] = _mm256_set1_pd(xi[k]);
    c.n[k] = _mm256_set1_pd(ni[k]);
  }
  c.support2 = _mm256_set1_pd(support * support);
  c.min_dot = _mm256_set1_pd(min_normal_dot);
}

// base[j_l] of the four candidates. Four scalar loads measured faster than vgatherdpd here (Zen 4).
TFSPH_AVX2 inline __m256d gather(const double* base, const std::uint32_t* idx) {
  return _mm256_set_pd(base[idx[3]], base[idx[2]], base[idx[1]], base[idx[0]]);
}

// The 3-vectors v[3 j_l .. 3 j_l + 2] of the four candidates, as three component vectors: one masked
// load per candidate (the mask keeps the load inside the array) and a 4×4 transpose.
TFSPH_AVX2 inline void load3(const double* v, const std::uint32_t* idx, __m256d out[3]) {
  const __m256i xyz = _mm256_set_epi64x(0, -1, -1, -1);
  const __m256d v0 = _mm256_maskload_pd(v + 3 * static_cast<size_t>(idx[0]), xyz);
  const __m256d v1 = _mm256_maskload_pd(v + 3 * static_cast<size_t>(idx[1]), xyz);
  const __m256d v2 = _mm256_maskload_pd(v + 3 * static_cast<size_t>(idx[2]), xyz);
  const __m256d v3 = _mm256_maskload_pd(v + 3 * static_cast<size_t>(idx[3]), xyz);
  const __m256d t0 = _mm256_unpacklo_pd(v0, v1);  // x0 x1 z0 z1
  const __m256d t1 = _mm256_unpackhi_pd(v0, v1);  // y0 y1 .  .
  const __m256d t2 = _mm256_unpacklo_pd(v2, v3);  // x2 x3 z2 z3
  const __m256d t3 = _mm256_unpackhi_pd(v2, v3);  // y2 y3 .  .
  out[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
  out[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
  out[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
}

// a·b of 3-vectors as vec3::dot: (a0 b0 + a1 b1) + a2 b2.
TFSPH_AVX2 inline __m256d dot3(const __m256d a[3], const __m256d b[3]) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a[0], b[0]), _mm256_mul_pd(a[1], b[1])), _mm256_mul_pd(a[2], b[2]));
}

// is_film_neighbor for candidates idx[0..3], and r_ij where it holds. Returns the bits.
TFSPH_AVX2 inline int film_block(const double* x, const double* normal, const std::uint32_t* idx, const Centre& c,
                                 Block& b) {
  b.j = idx;
  __m256d* xj = b.xj;
  __m256d d[3];
  load3(x, idx, xj);
  if (c.inside) {
    b.bits = 0xf;
  } else {
    for (int k = 0; k < 3; ++k) d[k] = _mm256_sub_pd(xj[k], c.x[k]);  // x_j − x_i, as is_film_neighbor
    b.bits = _mm256_movemask_pd(_mm256_cmp_pd(dot3(d, d), c.support2, _CMP_LT_OQ));
    if (!b.bits) return 0;
  }
  load3(normal, idx, b.nj);
  b.bits &= _mm256_movemask_pd(_mm256_cmp_pd(dot3(c.n, b.nj), c.min_dot, _CMP_GE_OQ));
  for (int k = 0; k < 3; ++k) b.r[k] = _mm256_sub_pd(c.x[k], xj[k]);
  return b.bits;
}

// r − (r·n) n (tangential_part) and its length (vec3::norm).
TFSPH_AVX2 inline __m256d tangential(const __m256d r[3], const __m256d n[3], __m256d t[3]) {
  const __m256d rn = dot3(r, n);
  for (int k = 0; k < 3; ++k) t[k] = _mm256_sub_pd(r[k], _mm256_mul_pd(rn, n[k]));
  return _mm256_sqrt_pd(dot3(t, t));
}

// FilmKernels::spiky_derivative: r >= H ? 0 : c (H − r)(H − r), as (c d) d.
TFSPH_AVX2 inline __m256d spiky_derivative(__m256d r, __m256d H, __m256d coefficient) {
  const __m256d d = _mm256_sub_pd(H, r);
  const __m256d v = _mm256_mul_pd(_mm256_mul_pd(coefficient, d), d);
  return _mm256_blendv_pd(v, _mm256_setzero_pd(), _mm256_cmp_pd(r, H, _CMP_GE_OQ));
}

// FilmKernels::laplacian_weight: (−2 W'(r)) / (r > floor ? r : floor).
TFSPH_AVX2 inline __m256d laplacian_weight(__m256d r, __m256d H, __m256d coefficient, __m256d floor) {
  const __m256d den = _mm256_blendv_pd(floor, r, _mm256_cmp_pd(r, floor, _CMP_GT_OQ));
  return _mm256_div_pd(_mm256_mul_pd(_mm256_set1_pd(-2.0), spiky_derivative(r, H, coefficient)), den);
}

// v v v v v, left to right.
TFSPH_AVX2 inline __m256d fifth(__m256d v) {
  return _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(v, v), v), v), v);
}

// kernels::detail::quintic_spline(r, H) times the coefficient (FilmKernels::quintic).
TFSPH_AVX2 inline __m256d quintic(__m256d r, __m256d H, __m256d coefficient) {
  const __m256d s = _mm256_div_pd(_mm256_mul_pd(_mm256_set1_pd(3.0), r), H);
  const __m256d zero = _mm256_setzero_pd();
  const __m256d a = _mm256_sub_pd(_mm256_set1_pd(3.0), s), b = _mm256_sub_pd(_mm256_set1_pd(2.0), s),
                c = _mm256_sub_pd(_mm256_set1_pd(1.0), s);
  __m256d w = fifth(a);
  w = _mm256_blendv_pd(w, _mm256_sub_pd(w, _mm256_mul_pd(_mm256_set1_pd(6.0), fifth(b))), _mm256_cmp_pd(b, zero, _CMP_GT_OQ));
  w = _mm256_blendv_pd(w, _mm256_add_pd(w, _mm256_mul_pd(_mm256_set1_pd(15.0), fifth(c))), _mm256_cmp_pd(c, zero, _CMP_GT_OQ));
  w = _mm256_blendv_pd(w, zero, _mm256_cmp_pd(r, H, _CMP_GE_OQ));
  return _mm256_mul_pd(coefficient, w);
}

// One block's lane terms of the divergence, A_j (u_j·ẽ1^j − u_i·ẽ1^i) W'(|r~|) (eqs. 15–17);
// clears the lanes of `bits` whose tangents are degenerate (|r~| = 0 or r along n_j). Used by
// film_operators.cpp's divergence blocks and curvature.cpp's fused Preliminaries blocks.
TFSPH_AVX2 inline __m256d divergence_terms(const Block& b, const double* velocity, __m256d area_j,
                                           __m256d rt_len, const __m256d rt[3], const __m256d u[3], __m256d H,
                                           __m256d slope, int& bits) {
  const __m256d zero = _mm256_setzero_pd(), tiny = _mm256_set1_pd(1e-12);
  __m256d e[3];
  const __m256d len = tangential(b.r, b.nj, e);  // unit_tangent(r, n_j)
  const __m256d r_len = _mm256_sqrt_pd(dot3(b.r, b.r));
  bits &= _mm256_movemask_pd(_mm256_cmp_pd(rt_len, zero, _CMP_GT_OQ));
  bits &= _mm256_movemask_pd(_mm256_cmp_pd(len, _mm256_mul_pd(tiny, r_len), _CMP_GT_OQ));
  if (!bits) return zero;
  __m256d e1j[3], uj[3];
  for (int d = 0; d < 3; ++d) e1j[d] = _mm256_div_pd(e[d], len);
  load3(velocity, b.j, uj);
  const __m256d u_along = _mm256_sub_pd(dot3(uj, e1j), _mm256_div_pd(dot3(u, rt), rt_len));
  return _mm256_mul_pd(_mm256_mul_pd(area_j, u_along), spiky_derivative(rt_len, H, slope));
}

// Four sums s_k (lanes of acc) each += a_k[l] for l = 0..3 in turn: a 4×4 transpose, then four
// vector adds, so every sum adds its four terms in list order.
TFSPH_AVX2 inline __m256d add_transposed(__m256d acc, __m256d a0, __m256d a1, __m256d a2, __m256d a3) {
  const __m256d t0 = _mm256_unpacklo_pd(a0, a1), t1 = _mm256_unpackhi_pd(a0, a1);
  const __m256d t2 = _mm256_unpacklo_pd(a2, a3), t3 = _mm256_unpackhi_pd(a2, a3);
  acc = _mm256_add_pd(acc, _mm256_permute2f128_pd(t0, t2, 0x20));
  acc = _mm256_add_pd(acc, _mm256_permute2f128_pd(t1, t3, 0x20));
  acc = _mm256_add_pd(acc, _mm256_permute2f128_pd(t0, t2, 0x31));
  acc = _mm256_add_pd(acc, _mm256_permute2f128_pd(t1, t3, 0x31));
  return acc;
}

// Lane masks of the sixteen 4-bit values (one load instead of broadcast, AND and compare).
struct LaneMasks {
  alignas(32) std::int64_t m[16][4];
  constexpr LaneMasks() : m{} {
    for (int bits = 0; bits < 16; ++bits)
      for (int l = 0; l < 4; ++l) m[bits][l] = (bits >> l) & 1 ? -1 : 0;
  }
};
inline constexpr LaneMasks kLaneMasks{};

// Lane mask of `bits` (0..15: movemask results of four lanes).
TFSPH_AVX2 inline __m256d lane_mask(int bits) {
  return _mm256_castsi256_pd(_mm256_load_si256(reinterpret_cast<const __m256i*>(kLaneMasks.m[bits])));
}

// sum += v[l] for every set bit l, lowest first: the scalar loop's order. The other lanes add +0.0,
// which leaves every sum unchanged except −0.0, and a sum that starts at +0.0 (or any value other
// than −0.0) never becomes −0.0 (x + y = −0 only for x = y = −0 when rounding to nearest).
TFSPH_AVX2 inline void add_masked_lanes(double& sum, __m256d v);
TFSPH_AVX2 inline void add_lanes(double& sum, __m256d v, int bits) {
  add_masked_lanes(sum, _mm256_blendv_pd(_mm256_setzero_pd(), v, lane_mask(bits)));
}

// sum += v[0], v[1], v[2], v[3] in turn, for v already ±0.0 in the lanes to leave out. The loops
// that get those ±0.0 by masking one coefficient (w or a force coefficient) rely on the other
// factors being finite in the rejected lanes: true for finite particle fields; a NaN or Inf
// already in a neighbour's position or velocity (a broken state, which check_film_speeds stops)
// could then reach a sum the scalar loop leaves it out of.
TFSPH_AVX2 inline void add_masked_lanes(double& sum, __m256d v) {
  const __m128d lo = _mm256_castpd256_pd128(v), hi = _mm256_extractf128_pd(v, 1);
  double s = sum;
  s += _mm_cvtsd_f64(lo);
  s += _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo));
  s += _mm_cvtsd_f64(hi);
  s += _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi));
  sum = s;
}

#else

inline bool& avx2_enabled() {
  static bool enabled = false;
  return enabled;
}
inline bool have_avx2() { return false; }
inline bool& avx512_enabled() {
  static bool enabled = false;
  return enabled;
}
inline bool have_avx512() { return false; }

#endif

}  // namespace tfsph::simd
