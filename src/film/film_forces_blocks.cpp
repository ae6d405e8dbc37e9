#include "film/film_forces_blocks.hpp"

#include <cmath>

#include "film/film_operators.hpp"
#include "film/film_simd.hpp"

namespace tfsph {

#if TFSPH_FILM_SIMD

namespace {

// Three sums (lanes 0..2 of acc) each add (or subtract) a_k[l] for l = 0..3 in turn.
TFSPH_AVX2 inline __m256d accumulate3(__m256d acc, const __m256d a[3], bool subtract) {
  const __m256d zero = _mm256_setzero_pd();
  const __m256d t0 = _mm256_unpacklo_pd(a[0], a[1]), t1 = _mm256_unpackhi_pd(a[0], a[1]);
  const __m256d t2 = _mm256_unpacklo_pd(a[2], zero), t3 = _mm256_unpackhi_pd(a[2], zero);
  const __m256d l0 = _mm256_permute2f128_pd(t0, t2, 0x20), l1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  const __m256d l2 = _mm256_permute2f128_pd(t0, t2, 0x31), l3 = _mm256_permute2f128_pd(t1, t3, 0x31);
  if (subtract) {
    acc = _mm256_sub_pd(acc, l0);
    acc = _mm256_sub_pd(acc, l1);
    acc = _mm256_sub_pd(acc, l2);
    return _mm256_sub_pd(acc, l3);
  }
  acc = _mm256_add_pd(acc, l0);
  acc = _mm256_add_pd(acc, l1);
  acc = _mm256_add_pd(acc, l2);
  return _mm256_add_pd(acc, l3);
}

TFSPH_AVX2 inline __m256d load3(const double v[3]) { return _mm256_set_pd(0.0, v[2], v[1], v[0]); }
TFSPH_AVX2 inline void store3(__m256d a, double v[3]) {
  alignas(32) double lane[4];
  _mm256_store_pd(lane, a);
  for (int k = 0; k < 3; ++k) v[k] = lane[k];
}

TFSPH_BLOCK_BODY size_t blocks_body(const FilmForceInput& in, size_t i, bool pressure, bool marangoni, bool viscous,
                                    bool vortical, std::span<const std::uint32_t> list, TangentialForceSums& sums) {
  const FilmKernels kernel(in.rule.support);
  const double* V = in.half_volume;
  const double* h = in.h;
  const __m256d H = _mm256_set1_pd(kernel.H), slope = _mm256_set1_pd(kernel.spiky_slope_coefficient);
  const __m256d floor = _mm256_set1_pd(kernel.laplacian_floor), quintic = _mm256_set1_pd(kernel.quintic_coefficient);
  const __m256d zero = _mm256_setzero_pd(), half = _mm256_set1_pd(0.5), abs_mask = _mm256_set1_pd(-0.0);
  const double qi_s = pressure ? in.pressure[i] / (h[i] * h[i]) : 0.0;
  const __m256d qi = _mm256_set1_pd(qi_s), Vi = _mm256_set1_pd(V[i]), hi = _mm256_set1_pd(h[i]);
  const __m256d area_i = _mm256_set1_pd(V[i] / h[i]);
  const __m256d gamma_i = _mm256_set1_pd(marangoni ? in.gamma[i] : 0.0);
  const double* ni = &in.normal[3 * i];
  const double* ui = &in.velocity[3 * i];
  const __m256d u_i[3] = {_mm256_set1_pd(viscous ? ui[0] : 0.0), _mm256_set1_pd(viscous ? ui[1] : 0.0),
                          _mm256_set1_pd(viscous ? ui[2] : 0.0)};
  simd::Centre c;
  simd::load_centre(&in.x[3 * i], ni, in.rule.support, in.rule.min_normal_dot, c);
  c.inside = simd::prefix_is_exact(*in.neighbors, in.rule.support);
  __m256d acc_p = load3(sums.pressure), acc_g = load3(sums.grad_gamma), acc_v = load3(sums.viscous),
          acc_z = load3(sums.vortex);
  size_t k = 0;
  for (; k + 4 <= list.size(); k += 4) {
    simd::Block b;
    if (!simd::film_block(in.x, in.normal, &list[k], c, b)) continue;
    // Each term's coefficient is +0.0 in the lanes that are not film neighbours (an AND, whatever
    // it held), and the vectors it multiplies are finite there (grad is zeroed where |r~| = 0), so
    // those lanes add ±0.0, which leaves every sum unchanged (none is ever −0.0: add_lanes).
    const __m256d mask = simd::lane_mask(b.bits);
    __m256d rt[3];
    const __m256d rt_len = simd::tangential(b.r, c.n, rt);
    // spiky_gradient: s r~ with s = W'/|r~|, zero where |r~| = 0.
    const __m256d s = _mm256_div_pd(simd::spiky_derivative(rt_len, H, slope), rt_len);
    const __m256d has_direction = _mm256_cmp_pd(rt_len, zero, _CMP_GT_OQ);
    __m256d grad[3];
    for (int q = 0; q < 3; ++q) grad[q] = _mm256_blendv_pd(zero, _mm256_mul_pd(s, rt[q]), has_direction);
    const __m256d Vj = simd::gather(V, b.j), hj = simd::gather(h, b.j);
    const __m256d area_j = _mm256_div_pd(Vj, hj);
    const __m256d h_pair = _mm256_mul_pd(half, _mm256_add_pd(hi, hj));
    __m256d term[3];
    if (pressure) {
      const __m256d qj = _mm256_div_pd(simd::gather(in.pressure, b.j), _mm256_mul_pd(hj, hj));
      const __m256d cp = _mm256_and_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(Vi, Vj), h_pair), _mm256_add_pd(qi, qj)), mask);
      for (int q = 0; q < 3; ++q) term[q] = _mm256_mul_pd(cp, grad[q]);
      acc_p = accumulate3(acc_p, term, true);
    }
    if (marangoni) {
      const __m256d cg = _mm256_and_pd(_mm256_mul_pd(area_j, _mm256_sub_pd(simd::gather(in.gamma, b.j), gamma_i)), mask);
      for (int q = 0; q < 3; ++q) term[q] = _mm256_mul_pd(cg, grad[q]);
      acc_g = accumulate3(acc_g, term, false);
    }
    if (viscous) {
      __m256d uj[3], du[3], dut[3];
      simd::load3(in.velocity, b.j, uj);
      for (int q = 0; q < 3; ++q) du[q] = _mm256_sub_pd(uj[q], u_i[q]);
      simd::tangential(du, c.n, dut);
      const __m256d cv = _mm256_and_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(area_i, area_j), h_pair),
                                                     simd::laplacian_weight(rt_len, H, slope, floor)),
                                       mask);
      for (int q = 0; q < 3; ++q) term[q] = _mm256_mul_pd(cv, dut[q]);
      acc_v = accumulate3(acc_v, term, false);
    }
    if (vortical) {
      const __m256d zeta = simd::gather(in.vorticity, b.j);
      // vec3::cross(n_i, r~)
      const __m256d turn[3] = {_mm256_sub_pd(_mm256_mul_pd(c.n[1], rt[2]), _mm256_mul_pd(c.n[2], rt[1])),
                               _mm256_sub_pd(_mm256_mul_pd(c.n[2], rt[0]), _mm256_mul_pd(c.n[0], rt[2])),
                               _mm256_sub_pd(_mm256_mul_pd(c.n[0], rt[1]), _mm256_mul_pd(c.n[1], rt[0]))};
      const __m256d cz = _mm256_and_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(area_j, simd::quintic(rt_len, H, quintic)), zeta),
                                                     _mm256_andnot_pd(abs_mask, zeta)),
                                       mask);
      for (int q = 0; q < 3; ++q) term[q] = _mm256_mul_pd(cz, turn[q]);
      acc_z = accumulate3(acc_z, term, false);
    }
  }
  store3(acc_p, sums.pressure);
  store3(acc_g, sums.grad_gamma);
  store3(acc_v, sums.viscous);
  store3(acc_z, sums.vortex);
  return k;
}
TFSPH_BLOCK_LOOP(blocks,
                 (const FilmForceInput& in, size_t i, bool pressure, bool marangoni, bool viscous, bool vortical,
                  std::span<const std::uint32_t> list, TangentialForceSums& sums),
                 (in, i, pressure, marangoni, viscous, vortical, list, sums))

}  // namespace

bool tangential_force_blocks_available() { return simd::have_avx2(); }

size_t tangential_force_blocks(const FilmForceInput& in, size_t i, bool pressure, bool marangoni, bool viscous,
                               bool vortical, std::span<const std::uint32_t> list, TangentialForceSums& sums) {
  if (!simd::have_avx2()) return 0;
  return blocks(in, i, pressure, marangoni, viscous, vortical, list, sums);
}

#else

bool tangential_force_blocks_available() { return false; }
size_t tangential_force_blocks(const FilmForceInput&, size_t, bool, bool, bool, bool, std::span<const std::uint32_t>,
                               TangentialForceSums&) {
  return 0;
}

#endif

}  // namespace tfsph
