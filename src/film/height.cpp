#include "film/height.hpp"

#include "film/film_operators.hpp"
#include "film/film_simd.hpp"
#include "geometry/local_frame.hpp"
#include "kernels/kernels2d.hpp"

namespace tfsph {

namespace {

#if TFSPH_FILM_SIMD
// The candidates of one particle four at a time; returns how many it took (a multiple of 4).
TFSPH_BLOCK_BODY size_t height_blocks_body(const double* x, const double* normal, const double* half_volume,
                                           std::span<const std::uint32_t> list, const simd::Centre& c,
                                           const FilmKernels& kernel, double& sum) {
  const __m256d H = _mm256_set1_pd(kernel.H), coefficient = _mm256_set1_pd(kernel.quintic_coefficient);
  size_t k = 0;
  for (; k + 4 <= list.size(); k += 4) {
    simd::Block b;
    if (!simd::film_block(x, normal, &list[k], c, b)) continue;
    __m256d t[3];
    const __m256d rt = simd::tangential(b.r, c.n, t);
    const __m256d term = _mm256_mul_pd(simd::gather(half_volume, b.j), simd::quintic(rt, H, coefficient));
    simd::add_lanes(sum, term, b.bits);
  }
  return k;
}
TFSPH_BLOCK_LOOP(height_blocks,
                 (const double* x, const double* normal, const double* half_volume,
                  std::span<const std::uint32_t> list, const simd::Centre& c, const FilmKernels& kernel, double& sum),
                 (x, normal, half_volume, list, c, kernel, sum))
#endif

}  // namespace

void compute_numerical_height(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                              const NeighborList& neighbors, const FilmNeighborRule& rule, double* h) {
  const double H = rule.support;
  const double self_weight = kernels::quintic2d(0.0, H);
  const FilmKernels kernel(H);
  [[maybe_unused]] const bool vector = simd::have_avx2();
  for (size_t i = 0; i < n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double* ni = &normal[3 * i];
    double sum = half_volume[i] * self_weight;
    std::span<const std::uint32_t> list = neighbors.within(i, rule.support);
#if TFSPH_FILM_SIMD
    if (vector) {
      simd::Centre c;
      simd::load_centre(xi, ni, rule.support, rule.min_normal_dot, c);
      c.inside = simd::prefix_is_exact(neighbors, rule.support);
      list = list.subspan(height_blocks(x, normal, half_volume, list, c, kernel, sum));
    }
#endif
    for (std::uint32_t j : list) {
      const double* xj = &x[3 * j];
      if (!is_film_neighbor(rule, xi, ni, xj, &normal[3 * j])) continue;
      double r[3];
      vec3::sub(xi, xj, r);
      sum += half_volume[j] * kernel.quintic(tangential_distance(r, ni));
    }
    h[i] = sum;
  }
}

}  // namespace tfsph
