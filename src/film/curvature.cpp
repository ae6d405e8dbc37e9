#include "film/curvature.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "film/film_operators.hpp"
#include "film/film_simd.hpp"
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
  Eigen::Matrix<double, 5, 5> normal_matrix = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> rhs;
  int k = 0;
  for (int c = 0; c < 5; ++c)
    for (int r = c; r < 5; ++r) normal_matrix(r, c) = sums.s[k++];
  for (int r = 0; r < 5; ++r) rhs(r) = sums.s[15 + r];
  const Eigen::LDLT<Eigen::Matrix<double, 5, 5>, Eigen::Lower> ldlt(normal_matrix);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-10)) return std::nan("");
  const Eigen::Matrix<double, 5, 1> c = ldlt.solve(rhs);
  // z/H = ½ (K11 H) u1² + ... , so K11 = c(2)/H.
  return (c(2) + c(4)) / H;
}

#if TFSPH_FILM_SIMD
// QuadricSums::add for the candidates four at a time (film_simd.hpp): the same per-pair arithmetic
// in the lanes, then each of the 20 sums adds its four terms in list order. Returns how many
// candidates it took.
TFSPH_AVX2 size_t quadric_blocks(const double* x, const double* normal, const double* area,
                                 std::span<const std::uint32_t> list, const simd::Centre& c, const double e1[3],
                                 const double e2[3], const FilmKernels& kernel, QuadricSums& sums) {
  const __m256d H = _mm256_set1_pd(kernel.H), slope_coefficient = _mm256_set1_pd(kernel.spiky_slope_coefficient);
  const __m256d half = _mm256_set1_pd(0.5), sign = _mm256_set1_pd(-0.0), zero = _mm256_setzero_pd();
  const __m256d E1[3] = {_mm256_set1_pd(e1[0]), _mm256_set1_pd(e1[1]), _mm256_set1_pd(e1[2])};
  const __m256d E2[3] = {_mm256_set1_pd(e2[0]), _mm256_set1_pd(e2[1]), _mm256_set1_pd(e2[2])};
  __m256d acc[5];
  for (int g = 0; g < 5; ++g) acc[g] = _mm256_loadu_pd(&sums.s[4 * g]);
  size_t k = 0;
  for (; k + 4 <= list.size(); k += 4) {
    simd::Block b;
    if (!simd::film_block(x, normal, &list[k], c, b)) continue;
    __m256d d[3];
    for (int q = 0; q < 3; ++q) d[q] = _mm256_sub_pd(b.xj[q], c.x[q]);  // = −r_ij
    const __m256d xi1 = simd::dot3(d, E1), xi2 = simd::dot3(d, E2), z = simd::dot3(d, c.n);
    const __m256d r = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(xi1, xi1), _mm256_mul_pd(xi2, xi2)));
    const __m256d slope = _mm256_xor_pd(simd::spiky_derivative(r, H, slope_coefficient), sign);
    const __m256d w = _mm256_mul_pd(simd::gather(area, b.j), slope);
    const __m256d u1 = _mm256_div_pd(xi1, H), u2 = _mm256_div_pd(xi2, H);
    const __m256d basis[5] = {u1, u2, _mm256_mul_pd(_mm256_mul_pd(half, u1), u1), _mm256_mul_pd(u1, u2),
                              _mm256_mul_pd(_mm256_mul_pd(half, u2), u2)};
    const __m256d mask = simd::lane_mask(b.bits);
    __m256d term[20];
    int q = 0;
    for (int col = 0; col < 5; ++col) {
      const __m256d wc = _mm256_mul_pd(w, basis[col]);
      for (int row = col; row < 5; ++row) term[q++] = _mm256_mul_pd(wc, basis[row]);
    }
    const __m256d wz = _mm256_div_pd(_mm256_mul_pd(w, z), H);
    for (int row = 0; row < 5; ++row) term[15 + row] = _mm256_mul_pd(wz, basis[row]);
    for (__m256d& t : term) t = _mm256_blendv_pd(zero, t, mask);
    for (int g = 0; g < 5; ++g)
      acc[g] = simd::add_transposed(acc[g], term[4 * g], term[4 * g + 1], term[4 * g + 2], term[4 * g + 3]);
    sums.count += static_cast<size_t>(__builtin_popcount(static_cast<unsigned>(b.bits)));
  }
  for (int g = 0; g < 5; ++g) _mm256_storeu_pd(&sums.s[4 * g], acc[g]);
  return k;
}
#endif

}  // namespace

void compute_mean_curvature(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                            const double* h, const NeighborList& neighbors, const FilmNeighborRule& rule,
                            double* two_kappa_c, const CurvatureOptions& options, const double* boundary) {
  const double H = rule.support;
  const double r_floor = 1e-3 * H;
  const FilmKernels kernel(H);
  // A_j = V_j/h_j once per particle (the same division as per pair, so the same bits).
  std::vector<double> area(neighbor_extent(neighbors, n_owned));
  for (size_t j = 0; j < area.size(); ++j) area[j] = half_volume[j] / h[j];
  // The vector blocks know no rim substitution: with rims the scalar loop runs (the same sums).
  [[maybe_unused]] const bool vector = simd::have_avx2() && boundary == nullptr;
  std::vector<NeighborTerm> terms;
  for (size_t i = 0; i < n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double* ni = &normal[3 * i];
    const double area_i = area[i];
    double e1[3], e2[3];
    tangent_basis(ni, e1, e2);
    // The default scheme folds each term into the fit's sums as it goes; the Laplacian schemes
    // (and the fit's rare fallback) need the terms themselves.
    QuadricSums sums;
    auto gather = [&](auto&& use, std::span<const std::uint32_t> list) {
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
        t.area = (boundary && boundary[j] != 0.0) ? area_i : area[j];
        use(t);
      }
    };
    auto collect = [&] {
      terms.clear();
      gather([&](const NeighborTerm& t) { terms.push_back(t); }, neighbors.within(i, rule.support));
    };
    double value = 0.0;
    switch (options.scheme) {
      case CurvatureScheme::kQuadraticFit:
      {
        std::span<const std::uint32_t> list = neighbors.within(i, rule.support);
#if TFSPH_FILM_SIMD
        if (vector) {
          simd::Centre c;
          simd::load_centre(xi, ni, rule.support, rule.min_normal_dot, c);
          list = list.subspan(quadric_blocks(x, normal, area.data(), list, c, e1, e2, kernel, sums));
        }
#endif
        gather([&](const NeighborTerm& t) { sums.add(t, H); }, list);
      }
        value = quadric_trace(sums, H);
        if (!std::isfinite(value)) {
          collect();
          value = laplacian_of_height(terms, CurvatureOptions{}, true);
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
