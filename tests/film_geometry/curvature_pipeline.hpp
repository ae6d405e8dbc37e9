#pragma once
// The curvature validation of Appendix B / Fig. 16 as one function, shared by the ctest test and
// the full-size driver (curvature_validation): random points on an analytic surface, then the film
// geometry passes exactly as a simulation's first step runs them (bootstrap PCA normals, signed,
// PCA again with the real neighbour rule, numerical height eq. 11, mean curvature eq. 21).
#include <cstdint>
#include <vector>

#include "film/curvature.hpp"
#include "geometry/analytic_surfaces.hpp"

namespace tfsph::validation {

struct CurvatureCase {
  AnalyticSurface surface = AnalyticSurface::kSphere;
  size_t n = 10000;
  double kernel_radius = 4.0;  // support H in units of the mean spacing sqrt(A/N)
  std::uint64_t seed = 1;
  double min_normal_dot = 0.2;
  bool exact_normals = false;  // use the analytic normals (isolates the operator's own error)
  double normal_jitter = 0.0;  // move points off the surface along the normal by U(−1, 1)·this·dx
                               // (robustness to out-of-surface noise; κ is still compared with the
                               // smooth surface's)
  CurvatureOptions options{};
};

struct CurvatureResult {
  SurfacePoints points;
  std::vector<double> kappa;      // numerical κ_c = ½ (2κ_c) per point
  std::vector<double> normal;     // normals used
  std::vector<double> h;          // numerical half-height
  std::vector<char> interior;     // at least one support radius from open edges
  double spacing = 0, support = 0, h0 = 0;
  size_t n_interior = 0;
  double mean_error = 0, rms_error = 0, max_abs_error = 0;  // of κ_c, interior points
  double max_abs_kappa = 0;       // max |exact κ_c| over interior points
  double rms_relative = 0;        // rms_error / max_abs_kappa
  double normal_rms_angle = 0;    // RMS angle between PCA and exact normals [rad]
  double h_rms_relative = 0;      // RMS of h/h0 − 1
  double mean_neighbors = 0;      // mean film neighbours per interior point
};

CurvatureResult run_curvature_case(const CurvatureCase& c);

}  // namespace tfsph::validation
