#include "film/film_operators.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "film/film_simd.hpp"

namespace tfsph {

using detail::particle_areas;
#if TFSPH_FILM_SIMD
using simd::divergence_terms;
#endif

namespace {

#if TFSPH_FILM_SIMD
// AVX2 blocks of four candidates (film_simd.hpp) for the loops below; each returns how many
// candidates it took and adds their terms to `sum` in list order.

// One block's lane terms of the Laplacian, weight_j L_ij.
TFSPH_AVX2 inline __m256d laplacian_terms(__m256d weight, __m256d rt_len, __m256d H, __m256d slope, __m256d floor) {
  return _mm256_mul_pd(weight, simd::laplacian_weight(rt_len, H, slope, floor));
}

TFSPH_AVX2 size_t divergence_blocks(const double* x, const double* normal, const double* area, const double* velocity,
                                    std::span<const std::uint32_t> list, const simd::Centre& c, const FilmKernels& kernel,
                                    const double* ui, double& sum) {
  const __m256d H = _mm256_set1_pd(kernel.H), slope = _mm256_set1_pd(kernel.spiky_slope_coefficient);
  const __m256d u[3] = {_mm256_set1_pd(ui[0]), _mm256_set1_pd(ui[1]), _mm256_set1_pd(ui[2])};
  size_t k = 0;
  for (; k + 4 <= list.size(); k += 4) {
    simd::Block b;
    if (!simd::film_block(x, normal, &list[k], c, b)) continue;
    __m256d rt[3];
    const __m256d rt_len = simd::tangential(b.r, c.n, rt);
    int bits = b.bits;
    const __m256d term = divergence_terms(b, velocity, simd::gather(area, b.j), rt_len, rt, u, H, slope, bits);
    if (bits) simd::add_lanes(sum, term, bits);
  }
  return k;
}

// Σ A_j (f_j − f_i) L_ij, or Σ A_j L_ij when f is null.
TFSPH_AVX2 size_t laplacian_blocks(const double* x, const double* normal, const double* area, const double* f,
                                   std::span<const std::uint32_t> list, const simd::Centre& c, const FilmKernels& kernel,
                                   double fi, double& sum) {
  const __m256d H = _mm256_set1_pd(kernel.H), slope = _mm256_set1_pd(kernel.spiky_slope_coefficient);
  const __m256d floor = _mm256_set1_pd(kernel.laplacian_floor), f_i = _mm256_set1_pd(fi);
  size_t k = 0;
  for (; k + 4 <= list.size(); k += 4) {
    simd::Block b;
    if (!simd::film_block(x, normal, &list[k], c, b)) continue;
    __m256d rt[3];
    const __m256d rt_len = simd::tangential(b.r, c.n, rt);
    __m256d weight = simd::gather(area, b.j);
    if (f) weight = _mm256_mul_pd(weight, _mm256_sub_pd(simd::gather(f, b.j), f_i));
    simd::add_lanes(sum, laplacian_terms(weight, rt_len, H, slope, floor), b.bits);
  }
  return k;
}

// divergence_blocks and laplacian_blocks (f = h) in one loop: the film rule, the loads of x_j,
// n_j, A_j and |r~| once for both. Each sum takes the same lane terms in the same order as in
// its own loop, so both are bitwise those of the two loops.
TFSPH_BLOCK_BODY size_t divergence_laplacian_blocks_body(const double* x, const double* normal, const double* area,
                                                         const double* velocity, const double* f,
                                                         std::span<const std::uint32_t> list, const simd::Centre& c,
                                                         const FilmKernels& kernel, const double* ui, double fi,
                                                         double& divergence, double& laplacian) {
  const __m256d H = _mm256_set1_pd(kernel.H), slope = _mm256_set1_pd(kernel.spiky_slope_coefficient);
  const __m256d floor = _mm256_set1_pd(kernel.laplacian_floor), f_i = _mm256_set1_pd(fi);
  const __m256d u[3] = {_mm256_set1_pd(ui[0]), _mm256_set1_pd(ui[1]), _mm256_set1_pd(ui[2])};
  size_t k = 0;
  for (; k + 4 <= list.size(); k += 4) {
    simd::Block b;
    if (!simd::film_block(x, normal, &list[k], c, b)) continue;
    __m256d rt[3];
    const __m256d rt_len = simd::tangential(b.r, c.n, rt);
    const __m256d area_j = simd::gather(area, b.j);
    const __m256d weight = _mm256_mul_pd(area_j, _mm256_sub_pd(simd::gather(f, b.j), f_i));
    simd::add_lanes(laplacian, laplacian_terms(weight, rt_len, H, slope, floor), b.bits);
    int bits = b.bits;
    const __m256d term = divergence_terms(b, velocity, area_j, rt_len, rt, u, H, slope, bits);
    if (bits) simd::add_lanes(divergence, term, bits);
  }
  return k;
}
TFSPH_BLOCK_LOOP(divergence_laplacian_blocks,
                 (const double* x, const double* normal, const double* area, const double* velocity, const double* f,
                  std::span<const std::uint32_t> list, const simd::Centre& c, const FilmKernels& kernel,
                  const double* ui, double fi, double& divergence, double& laplacian),
                 (x, normal, area, velocity, f, list, c, kernel, ui, fi, divergence, laplacian))

#endif

}  // namespace

namespace detail {

// A_j = V_j/h_j for every particle a pass can reach, evaluated once per particle rather than once
// per pair (the same division, so the same bits).
std::vector<double> particle_areas(size_t extent, const double* half_volume, const double* h) {
  std::vector<double> area(extent);
  for (size_t j = 0; j < extent; ++j) area[j] = half_volume[j] / h[j];
  return area;
}

}  // namespace detail

void symmetric_gradient(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                        const double* h, const double* f, const NeighborList& neighbors, const FilmNeighborRule& rule,
                        double* out) {
  const FilmKernels kernel(rule.support);
  // f_j/h_j² once per particle rather than once per pair (the same division, so the same bits).
  std::vector<double> q(neighbor_extent(neighbors, n_owned));
  for (size_t j = 0; j < q.size(); ++j) q[j] = f[j] / (h[j] * h[j]);
  for (size_t i = 0; i < n_owned; ++i) {
    const double qi = q[i];
    double g[3] = {0.0, 0.0, 0.0};
    FilmPair pair;
    for (std::uint32_t j : neighbors.within(i, rule.support)) {
      if (!film_pair(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j], pair)) continue;
      double grad[3];
      kernel.spiky_gradient(pair, grad);
      const double c = half_volume[j] * (qi + q[j]);
      for (int k = 0; k < 3; ++k) g[k] += c * grad[k];
    }
    for (int k = 0; k < 3; ++k) out[3 * i + k] = h[i] * g[k];
  }
}

void difference_gradient(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                         const double* h, const double* f, const NeighborList& neighbors, const FilmNeighborRule& rule,
                         double* out) {
  const FilmKernels kernel(rule.support);
  const std::vector<double> area = particle_areas(neighbor_extent(neighbors, n_owned), half_volume, h);
  for (size_t i = 0; i < n_owned; ++i) {
    double g[3] = {0.0, 0.0, 0.0};
    FilmPair pair;
    for (std::uint32_t j : neighbors.within(i, rule.support)) {
      if (!film_pair(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j], pair)) continue;
      double grad[3];
      kernel.spiky_gradient(pair, grad);
      const double c = area[j] * (f[j] - f[i]);
      for (int k = 0; k < 3; ++k) g[k] += c * grad[k];
    }
    for (int k = 0; k < 3; ++k) out[3 * i + k] = g[k];
  }
}

namespace {

// Unit tangential part of r with respect to n; false when it is (numerically) zero.
bool unit_tangent(const double r[3], const double n[3], double e[3]) {
  tangential_part(r, n, e);
  const double len = vec3::norm(e);
  if (!(len > 1e-12 * vec3::norm(r))) return false;
  for (int k = 0; k < 3; ++k) e[k] /= len;
  return true;
}

// The scalar divergence terms of particle i over `list`, added to `sum` in list order (the list
// tail after the vector blocks, or all of it). With `boundary`, rim neighbours take A_i.
double divergence_scalar(size_t i, std::span<const std::uint32_t> list, const double* x, const double* normal,
                         const double* velocity, const double* area, const FilmKernels& kernel,
                         const FilmNeighborRule& rule, const double* boundary, double sum) {
  const double* ui = &velocity[3 * i];
  FilmPair pair;
  for (std::uint32_t j : list) {
    if (!film_pair(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j], pair)) continue;
    // ∇_s W_ij = W'(r~) ẽ1^i with ẽ1^i = r~_ij/|r~_ij|, so ũ_ij·∇_s W_ij needs only the ẽ1
    // coordinate of ũ_ij (eq. 17): (u_j·ẽ1^j − u_i·ẽ1^i) W'. The same value as
    // nominal_velocity_difference(...)·spiky_gradient(...), without the ẽ2 axes.
    double e1j[3];
    if (!(pair.rt_len > 0.0) || !unit_tangent(pair.r, &normal[3 * j], e1j)) continue;
    const double u_along = (vec3::dot(&velocity[3 * j], e1j) - vec3::dot(ui, pair.rt) / pair.rt_len);
    const double area_j = (boundary && boundary[j] != 0.0) ? area[i] : area[j];
    sum += area_j * u_along * kernel.spiky_derivative(pair.rt_len);
  }
  return sum;
}

// The scalar Laplacian terms A_j (f_j − f_i) L_ij of particle i over `list`, added to `sum` in
// list order; neighbours with skip[j] != 0 are left out.
double laplacian_scalar(size_t i, std::span<const std::uint32_t> list, const double* x, const double* normal,
                        const double* area, const double* f, const FilmKernels& kernel, const FilmNeighborRule& rule,
                        const double* skip, double sum) {
  FilmPair pair;
  for (std::uint32_t j : list) {
    if (skip && skip[j] != 0.0) continue;
    if (!film_pair(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j], pair)) continue;
    sum += area[j] * (f[j] - f[i]) * kernel.laplacian_weight(pair.rt_len);
  }
  return sum;
}

}  // namespace

void nominal_velocity_difference(const double* xi, const double* ni, const double* ui, const double* xj,
                                 const double* nj, const double* uj, double out[3]) {
  double r[3];
  vec3::sub(xi, xj, r);
  double e1i[3], e1j[3];
  if (!unit_tangent(r, ni, e1i) || !unit_tangent(r, nj, e1j)) {
    out[0] = out[1] = out[2] = 0.0;
    return;
  }
  double e2i[3], e2j[3];
  vec3::cross(ni, e1i, e2i);  // eq. (15) with ñ_i = n_i
  vec3::cross(nj, e1j, e2j);
  // Eqs. (16)–(17): coordinates of u_j in j's frame minus those of u_i in i's frame, on i's axes.
  const double du = vec3::dot(uj, e1j) - vec3::dot(ui, e1i);
  const double dv = vec3::dot(uj, e2j) - vec3::dot(ui, e2i);
  for (int k = 0; k < 3; ++k) out[k] = du * e1i[k] + dv * e2i[k];
}

void surface_divergence(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                        const double* h, const double* velocity, const NeighborList& neighbors,
                        const FilmNeighborRule& rule, double* divergence, const double* boundary) {
  const FilmKernels kernel(rule.support);
  const size_t extent = neighbor_extent(neighbors, n_owned);
  const std::vector<double> area = particle_areas(extent, half_volume, h);
  // The vector blocks know no rim substitution: with rims the scalar loop takes every candidate.
  [[maybe_unused]] const bool vector = simd::have_avx2() && boundary == nullptr;
  for (size_t i = 0; i < n_owned; ++i) {
    double sum = 0.0;
    std::span<const std::uint32_t> list = neighbors.within(i, rule.support);
#if TFSPH_FILM_SIMD
    if (vector) {
      simd::Centre c;
      simd::load_centre(&x[3 * i], &normal[3 * i], rule.support, rule.min_normal_dot, c);
      c.inside = simd::prefix_is_exact(neighbors, rule.support);
      list = list.subspan(divergence_blocks(x, normal, area.data(), velocity, list, c, kernel, &velocity[3 * i], sum));
    }
#endif
    divergence[i] = divergence_scalar(i, list, x, normal, velocity, area.data(), kernel, rule, boundary, sum);
  }
}

void surface_laplacian(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                       const double* h, const double* f, const NeighborList& neighbors, const FilmNeighborRule& rule,
                       double* laplacian, const double* skip) {
  const FilmKernels kernel(rule.support);
  const size_t extent = neighbor_extent(neighbors, n_owned);
  const std::vector<double> area = particle_areas(extent, half_volume, h);
  // The vector blocks know no skip mask: with one the scalar loop takes every candidate.
  [[maybe_unused]] const bool vector = simd::have_avx2() && skip == nullptr;
  for (size_t i = 0; i < n_owned; ++i) {
    double sum = 0.0;
    if (skip && skip[i] != 0.0) {
      laplacian[i] = 0.0;
      continue;
    }
    std::span<const std::uint32_t> list = neighbors.within(i, rule.support);
#if TFSPH_FILM_SIMD
    if (vector) {
      simd::Centre c;
      simd::load_centre(&x[3 * i], &normal[3 * i], rule.support, rule.min_normal_dot, c);
      c.inside = simd::prefix_is_exact(neighbors, rule.support);
      list = list.subspan(laplacian_blocks(x, normal, area.data(), f, list, c, kernel, f[i], sum));
    }
#endif
    laplacian[i] = laplacian_scalar(i, list, x, normal, area.data(), f, kernel, rule, skip, sum);
  }
}

namespace {

// The time-step stiffness's row sum Σ_j A_j L_ij of particle i over `list`, added to `sum` in
// list order (laplacian_stiffness's scalar loop).
double stiffness_scalar(size_t i, std::span<const std::uint32_t> list, const double* x, const double* normal,
                        const double* area, const FilmKernels& kernel, const FilmNeighborRule& rule, double sum) {
  FilmPair pair;
  for (std::uint32_t j : list) {
    if (!film_pair(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j], pair)) continue;
    sum += area[j] * kernel.laplacian_weight(pair.rt_len);
  }
  return sum;
}


}  // namespace

double laplacian_stiffness(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                           const double* h, const NeighborList& neighbors, const FilmNeighborRule& rule) {
  const FilmKernels kernel(rule.support);
  const size_t extent = neighbor_extent(neighbors, n_owned);
  const std::vector<double> area = particle_areas(extent, half_volume, h);
  [[maybe_unused]] const bool vector = simd::have_avx2();
  double largest = 0.0;
  for (size_t i = 0; i < n_owned; ++i) {
    double sum = 0.0;
    std::span<const std::uint32_t> list = neighbors.within(i, rule.support);
#if TFSPH_FILM_SIMD
    if (vector) {
      simd::Centre c;
      simd::load_centre(&x[3 * i], &normal[3 * i], rule.support, rule.min_normal_dot, c);
      list = list.subspan(laplacian_blocks(x, normal, area.data(), nullptr, list, c, kernel, 0.0, sum));
    }
#endif
    largest = std::max(largest, stiffness_scalar(i, list, x, normal, area.data(), kernel, rule, sum));
  }
  return largest;
}

double surface_divergence_laplacian_and_stiffness(size_t n_owned, const double* x, const double* normal,
                                                  const double* half_volume, const double* h, const double* velocity,
                                                  const double* f, const NeighborList& neighbors,
                                                  const FilmNeighborRule& rule, double* divergence, double* laplacian) {
  // Two walks of the lists; the step itself gets all three (and the curvature fit) from one loop,
  // compute_divergence_kappa_h_and_curvature (film/curvature.hpp), with the same bits.
  surface_divergence_and_laplacian(n_owned, x, normal, half_volume, h, velocity, f, neighbors, rule, divergence,
                                   laplacian);
  return laplacian_stiffness(n_owned, x, normal, half_volume, h, neighbors, rule);
}

void surface_divergence_and_laplacian(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                                      const double* h, const double* velocity, const double* f,
                                      const NeighborList& neighbors, const FilmNeighborRule& rule, double* divergence,
                                      double* laplacian) {
  if (!simd::have_avx2()) {
    surface_divergence(n_owned, x, normal, half_volume, h, velocity, neighbors, rule, divergence);
    surface_laplacian(n_owned, x, normal, half_volume, h, f, neighbors, rule, laplacian);
    return;
  }
#if TFSPH_FILM_SIMD
  const FilmKernels kernel(rule.support);
  const std::vector<double> area = particle_areas(neighbor_extent(neighbors, n_owned), half_volume, h);
  for (size_t i = 0; i < n_owned; ++i) {
    const double* ui = &velocity[3 * i];
    double div = 0.0, lap = 0.0;
    std::span<const std::uint32_t> list = neighbors.within(i, rule.support);
    simd::Centre c;
    simd::load_centre(&x[3 * i], &normal[3 * i], rule.support, rule.min_normal_dot, c);
    c.inside = simd::prefix_is_exact(neighbors, rule.support);
    list = list.subspan(divergence_laplacian_blocks(x, normal, area.data(), velocity, f, list, c, kernel, ui, f[i], div, lap));
    // The tails by the two scalar loops (without rims or skip mask).
    divergence[i] = divergence_scalar(i, list, x, normal, velocity, area.data(), kernel, rule, nullptr, div);
    laplacian[i] = laplacian_scalar(i, list, x, normal, area.data(), f, kernel, rule, nullptr, lap);
  }
#endif
}

}  // namespace tfsph
