#include "film/curvature.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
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

// tr K of the weighted quadric fit, or NaN when the fit is singular. Coordinates are scaled by H
// so the linear and quadratic entries of the normal matrix are comparable and rcond means something.
double quadric_trace(const std::vector<NeighborTerm>& terms, double H) {
  if (terms.size() < 5) return std::nan("");
  Eigen::Matrix<double, 5, 5> normal_matrix = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
  for (const NeighborTerm& t : terms) {
    // Weights A_j |∇W_ij| (the SPH gradient weight). Weights that favour close neighbours more,
    // such as eq. (21)'s A_j|∇W|/r~ or A_j|∇W|/r~³, are 1.2–4× more sensitive to out-of-surface
    // noise in the positions for at most 30% less truncation error (docs/validation/curvature.md).
    const double w = t.area * t.slope;
    const double u1 = t.xi1 / H, u2 = t.xi2 / H;
    Eigen::Matrix<double, 5, 1> basis;
    basis << u1, u2, 0.5 * u1 * u1, u1 * u2, 0.5 * u2 * u2;
    normal_matrix.selfadjointView<Eigen::Lower>().rankUpdate(basis, w);
    rhs += (w * t.z / H) * basis;
  }
  const Eigen::LDLT<Eigen::Matrix<double, 5, 5>, Eigen::Lower> ldlt(normal_matrix);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-10)) return std::nan("");
  const Eigen::Matrix<double, 5, 1> c = ldlt.solve(rhs);
  // z/H = ½ (K11 H) u1² + ... , so K11 = c(2)/H.
  return (c(2) + c(4)) / H;
}

}  // namespace

void compute_mean_curvature(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                            const double* h, const NeighborList& neighbors, const FilmNeighborRule& rule,
                            double* two_kappa_c, const CurvatureOptions& options, const double* boundary) {
  const double H = rule.support;
  const double r_floor = 1e-3 * H;
  std::vector<NeighborTerm> terms;
  for (size_t i = 0; i < n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double* ni = &normal[3 * i];
    const double area_i = half_volume[i] / h[i];
    double e1[3], e2[3];
    tangent_basis(ni, e1, e2);
    terms.clear();
    for (std::uint32_t j : neighbors.of(i)) {
      const double* xj = &x[3 * j];
      if (!is_film_neighbor(rule, xi, ni, xj, &normal[3 * j])) continue;
      double d[3];
      vec3::sub(xj, xi, d);  // = −r_ij
      NeighborTerm t;
      t.xi1 = vec3::dot(d, e1);
      t.xi2 = vec3::dot(d, e2);
      t.z = vec3::dot(d, ni);
      const double r = std::sqrt(t.xi1 * t.xi1 + t.xi2 * t.xi2);
      t.slope = -kernels::spiky2d_derivative(r, H);
      t.r = std::max(r, r_floor);
      t.area = (boundary && boundary[j] != 0.0) ? area_i : half_volume[j] / h[j];
      terms.push_back(t);
    }
    double value = 0.0;
    switch (options.scheme) {
      case CurvatureScheme::kQuadraticFit:
        value = quadric_trace(terms, H);
        if (!std::isfinite(value)) value = laplacian_of_height(terms, CurvatureOptions{}, true);
        break;
      case CurvatureScheme::kNormalisedLaplacian: value = laplacian_of_height(terms, options, true); break;
      case CurvatureScheme::kPaperLaplacian: value = laplacian_of_height(terms, options, false); break;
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
