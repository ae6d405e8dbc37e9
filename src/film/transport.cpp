#include "film/transport.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "film/film_operators.hpp"
#include "film/film_simd.hpp"

namespace tfsph {

namespace {

#if TFSPH_FILM_SIMD
// The candidates of particle i four at a time (film_simd.hpp); returns how many it took. NF > 0:
// exactly NF fields, their values and sums held in registers across the blocks (each sum still
// adds its lane terms in list order); NF = 0: any number of fields.
template <int NF>
TFSPH_BLOCK_BODY size_t diffusion_blocks_n(size_t i, const double* x, const double* normal, const double* area,
                                           std::span<const std::uint32_t> list, const simd::Centre& c,
                                           const FilmKernels& kernel, std::span<const DiffusedField> fields,
                                           double* flux) {
  const __m256d H = _mm256_set1_pd(kernel.H), slope = _mm256_set1_pd(kernel.spiky_slope_coefficient);
  const __m256d floor = _mm256_set1_pd(kernel.laplacian_floor), half = _mm256_set1_pd(0.5);
  const __m256d area_i = _mm256_set1_pd(area[i]);
  constexpr int kHeld = NF > 0 ? NF : 1;
  const double* value[kHeld];
  __m256d value_i[kHeld];
  double sum[kHeld];
  for (int f = 0; f < NF; ++f) {
    value[f] = fields[static_cast<size_t>(f)].value;
    value_i[f] = _mm256_set1_pd(value[f][i]);
    sum[f] = flux[f];
  }
  size_t k = 0;
  for (; k + 4 <= list.size(); k += 4) {
    simd::Block b;
    if (!simd::film_block(x, normal, &list[k], c, b)) continue;
    __m256d rt[3], r_ji[3], t_ji[3];
    const __m256d rt_len = simd::tangential(b.r, c.n, rt);
    for (int q = 0; q < 3; ++q) r_ji[q] = _mm256_sub_pd(b.xj[q], c.x[q]);
    const __m256d len_ji = simd::tangential(r_ji, b.nj, t_ji);
    const __m256d weight_ij = simd::laplacian_weight(rt_len, H, slope, floor);
    const __m256d weight_ji = simd::laplacian_weight(len_ji, H, slope, floor);
    const __m256d coupling = _mm256_mul_pd(_mm256_mul_pd(area_i, simd::gather(area, b.j)),
                                           _mm256_mul_pd(half, _mm256_add_pd(weight_ij, weight_ji)));
    if constexpr (NF > 0) {
      const __m256d mask = simd::lane_mask(b.bits);
      for (int f = 0; f < NF; ++f)
        simd::add_masked_lanes(
            sum[f], _mm256_and_pd(_mm256_mul_pd(coupling, _mm256_sub_pd(simd::gather(value[f], b.j), value_i[f])), mask));
    } else {
      for (size_t f = 0; f < fields.size(); ++f) {
        const __m256d vi = _mm256_set1_pd(fields[f].value[i]);
        simd::add_lanes(flux[f], _mm256_mul_pd(coupling, _mm256_sub_pd(simd::gather(fields[f].value, b.j), vi)), b.bits);
      }
    }
  }
  for (int f = 0; f < NF; ++f) flux[f] = sum[f];
  return k;
}

TFSPH_BLOCK_BODY size_t diffusion_blocks_body(size_t i, const double* x, const double* normal, const double* area,
                                              std::span<const std::uint32_t> list, const simd::Centre& c,
                                              const FilmKernels& kernel, std::span<const DiffusedField> fields,
                                              double* flux) {
  switch (fields.size()) {
    case 1: return diffusion_blocks_n<1>(i, x, normal, area, list, c, kernel, fields, flux);
    case 2: return diffusion_blocks_n<2>(i, x, normal, area, list, c, kernel, fields, flux);
    default: return diffusion_blocks_n<0>(i, x, normal, area, list, c, kernel, fields, flux);
  }
}
TFSPH_BLOCK_LOOP(diffusion_blocks,
                 (size_t i, const double* x, const double* normal, const double* area,
                  std::span<const std::uint32_t> list, const simd::Centre& c, const FilmKernels& kernel,
                  std::span<const DiffusedField> fields, double* flux),
                 (i, x, normal, area, list, c, kernel, fields, flux))
#endif

}  // namespace

void compute_surface_tension(size_t n_owned, const double* surfactant, double gamma0, double gamma_a, double* gamma) {
  for (size_t i = 0; i < n_owned; ++i) gamma[i] = gamma0 - gamma_a * surfactant[i];
}

void diffuse_fields(size_t n_owned, const double* x, const double* normal, const double* half_volume, const double* h,
                    const NeighborList& neighbors, const FilmNeighborRule& rule, double dt,
                    std::span<const DiffusedField> fields, const double* boundary) {
  const FilmKernels kernel(rule.support);
  // A_j = V_j/h_j once per particle (the same division as per pair, so the same bits).
  std::vector<double> area(neighbor_extent(neighbors, n_owned));
  for (size_t j = 0; j < area.size(); ++j) area[j] = half_volume[j] / h[j];
  // The vector blocks know no rims: with them the scalar loop takes every candidate.
  [[maybe_unused]] const bool vector = simd::have_avx2() && boundary == nullptr;
  std::vector<double> flux(fields.size());
  for (size_t i = 0; i < n_owned; ++i) {
    for (double& f : flux) f = 0.0;
    if (boundary && boundary[i] != 0.0) {
      for (const DiffusedField& field : fields) field.updated[i] = field.value[i];
      continue;
    }
    const double area_i = area[i];
    FilmPair pair;
    std::span<const std::uint32_t> list = neighbors.within(i, rule.support);
#if TFSPH_FILM_SIMD
    if (vector) {
      simd::Centre c;
      simd::load_centre(&x[3 * i], &normal[3 * i], rule.support, rule.min_normal_dot, c);
      c.inside = simd::prefix_is_exact(neighbors, rule.support);
      list = list.subspan(diffusion_blocks(i, x, normal, area.data(), list, c, kernel, fields, flux.data()));
    }
#endif
    for (std::uint32_t j : list) {
      if (boundary && boundary[j] != 0.0) continue;
      const double* xj = &x[3 * j];
      const double* nj = &normal[3 * j];
      if (!film_pair(rule, &x[3 * i], &normal[3 * i], xj, nj, pair)) continue;
      double r_ji[3];
      vec3::sub(xj, &x[3 * i], r_ji);
      const double weight_ij = kernel.laplacian_weight(pair.rt_len);
      const double weight_ji = kernel.laplacian_weight(tangential_distance(r_ji, nj));
      const double c = (area_i * area[j]) * (0.5 * (weight_ij + weight_ji));
      for (size_t f = 0; f < fields.size(); ++f) flux[f] += c * (fields[f].value[j] - fields[f].value[i]);
    }
    for (size_t f = 0; f < fields.size(); ++f)
      fields[f].updated[i] = fields[f].value[i] + dt * fields[f].diffusivity * flux[f] / area_i;
  }
}

double vortex_profile(double distance, double radius) {
  if (!(distance < radius)) return 0.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * distance / radius));
}

}  // namespace tfsph
