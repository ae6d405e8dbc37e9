#include "film/normals.hpp"

#include <cmath>
#include <vector>

#include "film/film_simd.hpp"
#include "geometry/plane_fit.hpp"
#include "geometry/vec3.hpp"

namespace tfsph {

namespace {

#if TFSPH_FILM_SIMD
// PlaneFitAccumulator::add for the candidates four at a time (film_simd.hpp): sums[0] = Σ w,
// sums[1..3] = Σ w d, sums[4..9] = Σ (w d_a) d_b, each adding its terms in list order. Returns
// how many candidates it took.
TFSPH_BLOCK_BODY size_t plane_blocks_body(const double* x, const double* normal, std::span<const std::uint32_t> list,
                                          const simd::Centre& c, double support, double sums[12], size_t& count) {
  const __m256d H = _mm256_set1_pd(support), one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd();
  __m256d acc[3];
  for (int g = 0; g < 3; ++g) acc[g] = _mm256_loadu_pd(&sums[4 * g]);
  size_t k = 0;
  for (; k + 4 <= list.size(); k += 4) {
    simd::Block b;
    if (!simd::film_block(x, normal, &list[k], c, b)) continue;
    // Lanes that are not film neighbours get w = +0.0 (d is finite there), so they add only
    // ±0.0, which changes no sum (none is ever −0.0: add_lanes in film_simd.hpp).
    const __m256d mask = simd::lane_mask(b.bits);
    __m256d d[3];
    for (int q = 0; q < 3; ++q) d[q] = _mm256_sub_pd(b.xj[q], c.x[q]);
    const __m256d q = _mm256_div_pd(_mm256_sqrt_pd(simd::dot3(d, d)), H);
    __m256d w = _mm256_sub_pd(one, _mm256_mul_pd(_mm256_mul_pd(q, q), q));  // pca_weight
    w = _mm256_blendv_pd(zero, w, _mm256_and_pd(_mm256_cmp_pd(q, one, _CMP_LT_OQ), mask));
    const __m256d w0 = _mm256_mul_pd(w, d[0]), w1 = _mm256_mul_pd(w, d[1]), w2 = _mm256_mul_pd(w, d[2]);
    acc[0] = simd::add_transposed(acc[0], w, w0, w1, w2);
    acc[1] = simd::add_transposed(acc[1], _mm256_mul_pd(w0, d[0]), _mm256_mul_pd(w0, d[1]), _mm256_mul_pd(w0, d[2]),
                                  _mm256_mul_pd(w1, d[1]));
    acc[2] = simd::add_transposed(acc[2], _mm256_mul_pd(w1, d[2]), _mm256_mul_pd(w2, d[2]), zero, zero);
    count += static_cast<size_t>(__builtin_popcount(static_cast<unsigned>(b.bits)));
  }
  for (int g = 0; g < 3; ++g) _mm256_storeu_pd(&sums[4 * g], acc[g]);
  return k;
}
TFSPH_BLOCK_LOOP(plane_blocks,
                 (const double* x, const double* normal, std::span<const std::uint32_t> list, const simd::Centre& c,
                  double support, double sums[12], size_t& count),
                 (x, normal, list, c, support, sums, count))
#endif

}  // namespace

size_t compute_normals(size_t n_owned, const double* x, const NeighborList& neighbors, const FilmNeighborRule& rule,
                       double* normal) {
  std::vector<double> fresh(3 * n_owned);
  size_t kept = 0;
  [[maybe_unused]] const bool vector = simd::have_avx2();
  for (size_t i = 0; i < n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double* ni = &normal[3 * i];
    PlaneFitAccumulator fit;
    const double self[3] = {0.0, 0.0, 0.0};
    fit.add(self, 1.0);
    std::span<const std::uint32_t> list = neighbors.within(i, rule.support);
#if TFSPH_FILM_SIMD
    if (vector) {
      // The self term as add() leaves it, then the blocks, then the rest through add().
      double sums[12] = {};
      sums[0] = fit.weight();
      size_t count = fit.count();
      simd::Centre c;
      simd::load_centre(xi, ni, rule.support, rule.min_normal_dot, c);
      c.inside = simd::prefix_is_exact(neighbors, rule.support);
      list = list.subspan(plane_blocks(x, normal, list, c, rule.support, sums, count));
      fit = PlaneFitAccumulator::from_sums(count, sums[0], &sums[1], &sums[4]);
    }
#endif
    for (std::uint32_t j : list) {
      const double* xj = &x[3 * j];
      if (!is_film_neighbor(rule, xi, ni, xj, &normal[3 * j])) continue;
      double d[3];
      vec3::sub(xj, xi, d);  // offsets from x_i keep the covariance free of cancellation
      fit.add(d, pca_weight(vec3::norm(d), rule.support));
    }
    double n[3];
    if (!fit.normal(n)) {
      for (int k = 0; k < 3; ++k) fresh[3 * i + k] = ni[k];
      ++kept;
      continue;
    }
    const double sign = vec3::dot(n, ni) < 0.0 ? -1.0 : 1.0;
    for (int k = 0; k < 3; ++k) fresh[3 * i + k] = sign * n[k];
  }
  for (size_t k = 0; k < 3 * n_owned; ++k) normal[k] = fresh[k];
  return kept;
}

void orient_outward(size_t n_owned, const double* x, const double centre[3], double* normal) {
  for (size_t i = 0; i < n_owned; ++i) {
    double d[3];
    vec3::sub(&x[3 * i], centre, d);
    if (vec3::dot(d, &normal[3 * i]) < 0.0)
      for (int k = 0; k < 3; ++k) normal[3 * i + k] = -normal[3 * i + k];
  }
}

void orient_along(size_t n_owned, const double direction[3], double* normal) {
  for (size_t i = 0; i < n_owned; ++i)
    if (vec3::dot(direction, &normal[3 * i]) < 0.0)
      for (int k = 0; k < 3; ++k) normal[3 * i + k] = -normal[3 * i + k];
}

}  // namespace tfsph
