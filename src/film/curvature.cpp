#include "film/curvature.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "film/film_operators.hpp"
#include "film/film_simd.hpp"
#include "film/ldlt5.hpp"
#include "film/pressure.hpp"
#include "geometry/local_frame.hpp"
#include "kernels/kernels2d.hpp"

namespace tfsph {

namespace {

struct NeighborTerm {
  double xi1, xi2;  // tangential coordinates of x_j − x_i in i's frame
  double z;         // (x_j − x_i)·n_i
  double r;         // |r~_ij|, floored
  double area;      // A_j = V_j / h_j
  double slope;     // |dW/dr|(|r~_ij|), Spiky
};

// Eq. (21), optionally normalised by its kernel moment and with the metric of eq. (14).
double laplacian_of_height(const std::vector<NeighborTerm>& terms, const CurvatureOptions& options,
                           bool normalise) {
  // Height-function gradient for the metric: difference form of eq. (13) on z (z_i = 0),
  // corrected by B = Σ A_j |W'| ξ ξᵀ / r~ so that it is exact for a plane.
  double g1 = 0.0, g2 = 0.0;
  if (options.metric) {
    double b11 = 0.0, b12 = 0.0, b22 = 0.0, s1 = 0.0, s2 = 0.0;
    for (const NeighborTerm& t : terms) {
      const double w = t.area * t.slope / t.r;
      b11 += w * t.xi1 * t.xi1;
      b12 += w * t.xi1 * t.xi2;
      b22 += w * t.xi2 * t.xi2;
      s1 += w * t.z * t.xi1;
      s2 += w * t.z * t.xi2;
    }
    const double det = b11 * b22 - b12 * b12;
    if (det > 1e-12 * (b11 + b22) * (b11 + b22)) {  // else neighbours on a line: no gradient
      g1 = (b22 * s1 - b12 * s2) / det;
      g2 = (b11 * s2 - b12 * s1) / det;
    }
  }
  // g⁻¹ = I − ∇z∇zᵀ/(1 + |∇z|²) for g = I + ∇z∇zᵀ (Sherman–Morrison).
  const double metric_scale = 1.0 / (1.0 + g1 * g1 + g2 * g2);
  double laplacian = 0.0, moment = 0.0;
  for (const NeighborTerm& t : terms) {
    double slope = t.slope;
    if (options.metric) {
      const double u1 = t.xi1 / t.r, u2 = t.xi2 / t.r;  // |g⁻¹ r̂|
      const double proj = (g1 * u1 + g2 * u2) * metric_scale;
      const double v1 = u1 - proj * g1, v2 = u2 - proj * g2;
      slope *= std::sqrt(v1 * v1 + v2 * v2);
    }
    laplacian += t.area * t.z * 2.0 * slope / t.r;  // eq. (21)
    moment += t.area * slope * t.r;
  }
  // The continuum value of ½ Σ A_j |W'| r~ is ½ ∫ |W'(r)| r dA = ∫ W dA = 1.
  if (!normalise) return laplacian;
  return moment > 0.0 ? laplacian / (0.5 * moment) : 0.0;
}

// Normal equations of the weighted quadric fit, accumulated neighbour by neighbour. The
// arithmetic is that of Eigen's rankUpdate(basis, w) on the lower triangle, element (r, c) +=
// (w b_c) b_r, and of rhs += (w z / H) basis, written out so the compiler keeps the 20 sums in
// registers (same operations in the same order, so the same bits).
struct QuadricSums {
  // s[0..14]: the lower triangle, column by column: (0,0) (1,0) .. (4,0) (1,1) .. (4,4);
  // s[15..19]: the right-hand side.
  double s[20] = {};
  size_t count = 0;

  void add(const NeighborTerm& t, double H) {
    // Weights A_j |∇W_ij| (the SPH gradient weight). Weights that favour close neighbours more,
    // such as eq. (21)'s A_j|∇W|/r~ or A_j|∇W|/r~³, are 1.2–4× more sensitive to out-of-surface
    // noise in the positions for at most 30% less truncation error (docs/validation/curvature.md).
    const double w = t.area * t.slope;
    const double u1 = t.xi1 / H, u2 = t.xi2 / H;
    const double b[5] = {u1, u2, 0.5 * u1 * u1, u1 * u2, 0.5 * u2 * u2};
    int k = 0;
    for (int c = 0; c < 5; ++c) {
      const double wc = w * b[c];
      for (int r = c; r < 5; ++r) s[k++] += wc * b[r];
    }
    const double wz = w * t.z / H;
    for (int r = 0; r < 5; ++r) s[15 + r] += wz * b[r];
    ++count;
  }
};

// tr K of the weighted quadric fit, or NaN when the fit is singular. Coordinates are scaled by H
// so the linear and quadratic entries of the normal matrix are comparable and rcond means something.
double quadric_trace(const QuadricSums& sums, double H) {
  if (sums.count < 5) return std::nan("");
  double a[5][5] = {}, b[5], c[5];
  int k = 0;
  for (int col = 0; col < 5; ++col)
    for (int r = col; r < 5; ++r) a[r][col] = sums.s[k++];
  for (int r = 0; r < 5; ++r) b[r] = sums.s[15 + r];
  detail::Ldlt5 f;
  if (detail::ldlt5_factor(a, f) && detail::well_conditioned(a, f)) {
    detail::ldlt5_solve(f, b, c);
  } else {
    // A pivot <= 0 or a fit near the rcond threshold: Eigen decides, as it always did.
    Eigen::Matrix<double, 5, 5> normal_matrix;
    Eigen::Matrix<double, 5, 1> rhs;
    for (int r = 0; r < 5; ++r) {
      rhs(r) = b[r];
      for (int col = 0; col < 5; ++col) normal_matrix(r, col) = a[r][col];
    }
    const Eigen::LDLT<Eigen::Matrix<double, 5, 5>, Eigen::Lower> ldlt(normal_matrix);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-10)) return std::nan("");
    const Eigen::Matrix<double, 5, 1> x = ldlt.solve(rhs);
    for (int r = 0; r < 5; ++r) c[r] = x(r);
  }
  // z/H = ½ (K11 H) u1² + ... , so K11 = c(2)/H.
  return (c[2] + c[4]) / H;
}

// Particle i's pair terms over `list` (the scalar loop), handed to `use` in list order. With
// `boundary`, a rim neighbour's area is A_i.
template <class Use>
void gather_terms(size_t i, std::span<const std::uint32_t> list, const double* x, const double* normal,
                  const double* area, const double e1[3], const double e2[3], const FilmKernels& kernel,
                  const FilmNeighborRule& rule, const double* boundary, Use&& use) {
  const double* xi = &x[3 * i];
  const double* ni = &normal[3 * i];
  const double r_floor = 1e-3 * rule.support;
  for (std::uint32_t j : list) {
    const double* xj = &x[3 * j];
    if (!is_film_neighbor(rule, xi, ni, xj, &normal[3 * j])) continue;
    double d[3];
    vec3::sub(xj, xi, d);  // = −r_ij
    NeighborTerm t;
    t.xi1 = vec3::dot(d, e1);
    t.xi2 = vec3::dot(d, e2);
    t.z = vec3::dot(d, ni);
    const double r = std::sqrt(t.xi1 * t.xi1 + t.xi2 * t.xi2);
    t.slope = -kernel.spiky_derivative(r);
    t.r = std::max(r, r_floor);
    t.area = (boundary && boundary[j] != 0.0) ? area[i] : area[j];
    use(t);
  }
}

// 2κ_c,i of the default scheme from the fit's sums; where the fit is singular, the normalised
// Laplacian over i's terms (gathered again: rare).
double fit_curvature(size_t i, const QuadricSums& sums, const double* x, const double* normal, const double* area,
                     const double e1[3], const double e2[3], const FilmKernels& kernel, const NeighborList& neighbors,
                     const FilmNeighborRule& rule, const double* boundary, std::vector<NeighborTerm>& terms) {
  const double value = quadric_trace(sums, rule.support);
  if (std::isfinite(value)) return value;
  terms.clear();
  gather_terms(i, neighbors.within(i, rule.support), x, normal, area, e1, e2, kernel, rule, boundary,
               [&](const NeighborTerm& t) { terms.push_back(t); });
  return laplacian_of_height(terms, CurvatureOptions{}, true);
}

#if TFSPH_FILM_SIMD
// One block's 20 terms of the fit's sums (QuadricSums::add in the lanes), added to acc, each sum
// taking its four lane terms in list order. w = 0 in the lanes that are not film neighbours (mask),
// so all 20 of their terms are ±0.0 (the other factors are finite: offsets of real candidates),
// and x + (±0.0) = x for every sum here: each starts at +0.0 and so is never −0.0 (add_lanes in
// film_simd.hpp).
TFSPH_BLOCK_BODY void add_quadric_block(const simd::Block& b, const simd::Centre& c, const __m256d E1[3],
                                        const __m256d E2[3], __m256d area_j, __m256d mask, __m256d H,
                                        __m256d slope_coefficient, __m256d acc[5]) {
  const __m256d half = _mm256_set1_pd(0.5), sign = _mm256_set1_pd(-0.0);
  __m256d d[3];
  for (int q = 0; q < 3; ++q) d[q] = _mm256_sub_pd(b.xj[q], c.x[q]);  // = −r_ij
  const __m256d xi1 = simd::dot3(d, E1), xi2 = simd::dot3(d, E2), z = simd::dot3(d, c.n);
  const __m256d r = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(xi1, xi1), _mm256_mul_pd(xi2, xi2)));
  const __m256d slope = _mm256_xor_pd(simd::spiky_derivative(r, H, slope_coefficient), sign);
  const __m256d w = _mm256_and_pd(_mm256_mul_pd(area_j, slope), mask);
  const __m256d u1 = _mm256_div_pd(xi1, H), u2 = _mm256_div_pd(xi2, H);
  const __m256d basis[5] = {u1, u2, _mm256_mul_pd(_mm256_mul_pd(half, u1), u1), _mm256_mul_pd(u1, u2),
                            _mm256_mul_pd(_mm256_mul_pd(half, u2), u2)};
  __m256d term[20];
  int q = 0;
  for (int col = 0; col < 5; ++col) {
    const __m256d wc = _mm256_mul_pd(w, basis[col]);
    for (int row = col; row < 5; ++row) term[q++] = _mm256_mul_pd(wc, basis[row]);
  }
  const __m256d wz = _mm256_div_pd(_mm256_mul_pd(w, z), H);
  for (int row = 0; row < 5; ++row) term[15 + row] = _mm256_mul_pd(wz, basis[row]);
  for (int g = 0; g < 5; ++g)
    acc[g] = simd::add_transposed(acc[g], term[4 * g], term[4 * g + 1], term[4 * g + 2], term[4 * g + 3]);
}

// QuadricSums::add for the candidates four at a time (film_simd.hpp): the same per-pair arithmetic
// in the lanes, then each of the 20 sums adds its four terms in list order. Returns how many
// candidates it took.
TFSPH_BLOCK_BODY size_t quadric_blocks_body(const double* x, const double* normal, const double* area,
                                            std::span<const std::uint32_t> list, const simd::Centre& c,
                                            const double e1[3], const double e2[3], const FilmKernels& kernel,
                                            QuadricSums& sums) {
  const __m256d H = _mm256_set1_pd(kernel.H), slope_coefficient = _mm256_set1_pd(kernel.spiky_slope_coefficient);
  const __m256d E1[3] = {_mm256_set1_pd(e1[0]), _mm256_set1_pd(e1[1]), _mm256_set1_pd(e1[2])};
  const __m256d E2[3] = {_mm256_set1_pd(e2[0]), _mm256_set1_pd(e2[1]), _mm256_set1_pd(e2[2])};
  __m256d acc[5];
  for (int g = 0; g < 5; ++g) acc[g] = _mm256_loadu_pd(&sums.s[4 * g]);
  size_t k = 0;
  for (; k + 4 <= list.size(); k += 4) {
    simd::Block b;
    if (!simd::film_block(x, normal, &list[k], c, b)) continue;
    add_quadric_block(b, c, E1, E2, simd::gather(area, b.j), simd::lane_mask(b.bits), H, slope_coefficient, acc);
    sums.count += static_cast<size_t>(__builtin_popcount(static_cast<unsigned>(b.bits)));
  }
  for (int g = 0; g < 5; ++g) _mm256_storeu_pd(&sums.s[4 * g], acc[g]);
  return k;
}
TFSPH_BLOCK_LOOP(quadric_blocks,
                 (const double* x, const double* normal, const double* area, std::span<const std::uint32_t> list,
                  const simd::Centre& c, const double e1[3], const double e2[3], const FilmKernels& kernel,
                  QuadricSums& sums),
                 (x, normal, area, list, c, e1, e2, kernel, sums))

// The Preliminaries sums of particle i over the same film neighbours: ∇_s·u (eqs. 15–17), the
// κ_h Laplacian Σ A_j (h_j − h_i) L_ij, the time-step stiffness Σ A_j L_ij and the quadric fit.
struct PreliminarySums {
  double divergence = 0.0, laplacian = 0.0, stiffness = 0.0;
  QuadricSums fit;
};

// film_operators.cpp's divergence_laplacian_blocks (with laplacian_stiffness's row sum) and quadric_blocks in one loop: the
// film rule, the loads of x_j, n_j and A_j once for all four. Each sum takes the lane terms of
// its own loop, computed by the same operations, in the same order, so all are bitwise those of
// the separate loops (the two kinds of pair geometry differ: |r~| of r~ = r − (r·n) n for the
// operators, √(ξ1² + ξ2²) for the fit, so each keeps its own). The list's last 1–3 candidates
// take a block too, padded with the first of them and masked (the scalar loops' terms, as every
// block's): it takes the whole list.
TFSPH_BLOCK_BODY size_t preliminary_blocks_body(const double* x, const double* normal, const double* area,
                                                const double* velocity, const double* h,
                                                std::span<const std::uint32_t> list, const simd::Centre& c,
                                                const double e1[3], const double e2[3], const FilmKernels& kernel,
                                                const double* ui, double hi, PreliminarySums& sums) {
  const __m256d H = _mm256_set1_pd(kernel.H), slope_coefficient = _mm256_set1_pd(kernel.spiky_slope_coefficient);
  const __m256d floor = _mm256_set1_pd(kernel.laplacian_floor), h_i = _mm256_set1_pd(hi);
  const __m256d u[3] = {_mm256_set1_pd(ui[0]), _mm256_set1_pd(ui[1]), _mm256_set1_pd(ui[2])};
  const __m256d zero = _mm256_setzero_pd();
  const __m256d E1[3] = {_mm256_set1_pd(e1[0]), _mm256_set1_pd(e1[1]), _mm256_set1_pd(e1[2])};
  const __m256d E2[3] = {_mm256_set1_pd(e2[0]), _mm256_set1_pd(e2[1]), _mm256_set1_pd(e2[2])};
  // The three operator sums as the lanes of one vector (lane 3 unused), added by one transpose:
  // each lane still adds its four terms in list order; rejected lanes add +0.0 (add_lanes).
  __m256d operators = _mm256_set_pd(0.0, sums.stiffness, sums.laplacian, sums.divergence);
  size_t count = sums.fit.count;
  __m256d acc[5];
  for (int g = 0; g < 5; ++g) acc[g] = _mm256_loadu_pd(&sums.fit.s[4 * g]);
  for (size_t k = 0; k < list.size(); k += 4) {
    const std::uint32_t* idx = &list[k];
    int valid = 0xf;
    std::uint32_t padded[4];
    if (k + 4 > list.size()) {
      const size_t rest = list.size() - k;
      for (size_t l = 0; l < 4; ++l) padded[l] = list[l < rest ? k + l : k];
      idx = padded;
      valid = (1 << rest) - 1;
    }
    simd::Block b;
    if (!(simd::film_block(x, normal, idx, c, b) & valid)) continue;
    b.bits &= valid;
    const __m256d mask = simd::lane_mask(b.bits);
    const __m256d area_j = simd::gather(area, b.j);
    {
      // Divergence, κ_h and stiffness, as divergence_laplacian_blocks and laplacian_stiffness.
      __m256d rt[3];
      const __m256d rt_len = simd::tangential(b.r, c.n, rt);
      const __m256d weight = simd::laplacian_weight(rt_len, H, slope_coefficient, floor);
      const __m256d laplacian =
          _mm256_mul_pd(_mm256_mul_pd(area_j, _mm256_sub_pd(simd::gather(h, b.j), h_i)), weight);
      const __m256d stiffness = _mm256_mul_pd(area_j, weight);
      int bits = b.bits;
      __m256d divergence = simd::divergence_terms(b, velocity, area_j, rt_len, rt, u, H, slope_coefficient, bits);
      divergence = bits ? _mm256_and_pd(divergence, simd::lane_mask(bits)) : zero;
      operators = simd::add_transposed(operators, divergence, _mm256_and_pd(laplacian, mask),
                                       _mm256_and_pd(stiffness, mask), zero);
    }
    // The fit, as quadric_blocks.
    add_quadric_block(b, c, E1, E2, area_j, mask, H, slope_coefficient, acc);
    count += static_cast<size_t>(__builtin_popcount(static_cast<unsigned>(b.bits)));
  }
  for (int g = 0; g < 5; ++g) _mm256_storeu_pd(&sums.fit.s[4 * g], acc[g]);
  sums.fit.count = count;
  alignas(32) double lanes[4];
  _mm256_store_pd(lanes, operators);
  sums.divergence = lanes[0];
  sums.laplacian = lanes[1];
  sums.stiffness = lanes[2];
  return list.size();
}
// Both builds only: the caller picks one per pass.
TFSPH_BLOCK_LOOP_BUILDS(preliminary_blocks,
                        (const double* x, const double* normal, const double* area, const double* velocity,
                         const double* h, std::span<const std::uint32_t> list, const simd::Centre& c,
                         const double e1[3], const double e2[3], const FilmKernels& kernel, const double* ui,
                         double hi, PreliminarySums& sums),
                        (x, normal, area, velocity, h, list, c, e1, e2, kernel, ui, hi, sums))
#endif

}  // namespace

void compute_mean_curvature(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                            const double* h, const NeighborList& neighbors, const FilmNeighborRule& rule,
                            double* two_kappa_c, const CurvatureOptions& options, const double* boundary) {
  const double H = rule.support;
  const FilmKernels kernel(H);
  // A_j = V_j/h_j once per particle (the same division as per pair, so the same bits).
  const std::vector<double> area = detail::particle_areas(neighbor_extent(neighbors, n_owned), half_volume, h);
  // The vector blocks know no rim substitution: with rims the scalar loop runs (the same sums).
  [[maybe_unused]] const bool vector = simd::have_avx2() && boundary == nullptr;
  std::vector<NeighborTerm> terms;
  for (size_t i = 0; i < n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double* ni = &normal[3 * i];
    double e1[3], e2[3];
    tangent_basis(ni, e1, e2);
    // The default scheme folds each term into the fit's sums as it goes; the Laplacian schemes
    // (and the fit's rare fallback) need the terms themselves.
    auto collect = [&] {
      terms.clear();
      gather_terms(i, neighbors.within(i, rule.support), x, normal, area.data(), e1, e2, kernel, rule, boundary,
                   [&](const NeighborTerm& t) { terms.push_back(t); });
    };
    double value = 0.0;
    switch (options.scheme) {
      case CurvatureScheme::kQuadraticFit:
      {
        QuadricSums sums;
        std::span<const std::uint32_t> list = neighbors.within(i, rule.support);
#if TFSPH_FILM_SIMD
        if (vector) {
          simd::Centre c;
          simd::load_centre(xi, ni, rule.support, rule.min_normal_dot, c);
          c.inside = simd::prefix_is_exact(neighbors, rule.support);
          list = list.subspan(quadric_blocks(x, normal, area.data(), list, c, e1, e2, kernel, sums));
        }
#endif
        gather_terms(i, list, x, normal, area.data(), e1, e2, kernel, rule, boundary,
                     [&](const NeighborTerm& t) { sums.add(t, H); });
        value = fit_curvature(i, sums, x, normal, area.data(), e1, e2, kernel, neighbors, rule, boundary, terms);
      }
        break;
      case CurvatureScheme::kNormalisedLaplacian:
        collect();
        value = laplacian_of_height(terms, options, true);
        break;
      case CurvatureScheme::kPaperLaplacian:
        collect();
        value = laplacian_of_height(terms, options, false);
        break;
    }
    two_kappa_c[i] = value;
  }
}

void compute_divergence_kappa_h_and_curvature(size_t n_owned, const double* x, const double* normal,
                                              const double* half_volume, const double* h, const double* velocity,
                                              const NeighborList& neighbors, const FilmNeighborRule& rule,
                                              double* divergence, double* kappa_h, double* two_kappa_c,
                                              double* stiffness) {
  if (!simd::have_avx2()) {
    // The scalar loops: one loop cannot save more than the list walk here.
    compute_divergence_and_kappa_h(n_owned, x, normal, half_volume, h, velocity, neighbors, rule, divergence, kappa_h,
                                   stiffness);
    compute_mean_curvature(n_owned, x, normal, half_volume, h, neighbors, rule, two_kappa_c);
    return;
  }
#if TFSPH_FILM_SIMD
  const double H = rule.support;
  const FilmKernels kernel(H);
  const std::vector<double> area = detail::particle_areas(neighbor_extent(neighbors, n_owned), half_volume, h);
  const bool exact = simd::prefix_is_exact(neighbors, H);
  const bool avx512 = simd::have_avx512();
  std::vector<NeighborTerm> terms;
  double largest = 0.0;
  for (size_t i = 0; i < n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double* ni = &normal[3 * i];
    const double* ui = &velocity[3 * i];
    double e1[3], e2[3];
    tangent_basis(ni, e1, e2);
    simd::Centre c;
    simd::load_centre(xi, ni, H, rule.min_normal_dot, c);
    c.inside = exact;
    PreliminarySums sums;
    const std::span<const std::uint32_t> list = neighbors.within(i, H);
    if (avx512)
      preliminary_blocks_avx512(x, normal, area.data(), velocity, h, list, c, e1, e2, kernel, ui, h[i], sums);
    else
      preliminary_blocks_avx2(x, normal, area.data(), velocity, h, list, c, e1, e2, kernel, ui, h[i], sums);
    // The blocks take the whole list (the last one padded and masked).
    divergence[i] = sums.divergence;
    kappa_h[i] = sums.laplacian;
    kappa_h[i] *= 0.5;  // κ_h = ½ ∇²_s h, halved as compute_kappa_h does
    largest = std::max(largest, sums.stiffness);
    two_kappa_c[i] = fit_curvature(i, sums.fit, x, normal, area.data(), e1, e2, kernel, neighbors, rule, nullptr, terms);
  }
  if (stiffness) *stiffness = largest;
#endif
}

CurvatureScheme parse_curvature_scheme(const char* name) {
  const std::string s = name ? name : "";
  if (s == "fit") return CurvatureScheme::kQuadraticFit;
  if (s == "normalised") return CurvatureScheme::kNormalisedLaplacian;
  if (s == "paper") return CurvatureScheme::kPaperLaplacian;
  fail("unknown curvature scheme '" + s + "': expected fit, normalised or paper");
}

const char* curvature_scheme_name(CurvatureScheme scheme) {
  switch (scheme) {
    case CurvatureScheme::kQuadraticFit: return "fit";
    case CurvatureScheme::kNormalisedLaplacian: return "normalised";
    case CurvatureScheme::kPaperLaplacian: return "paper";
  }
  return "?";
}

}  // namespace tfsph
