#pragma once
// Shape measures of a set of bulk particles.
// drop_shape: the sphericity measure of docs/validation/bulk.md (same as tools/bulk_shape.py): surface
// particles |n| > 0.6; the surface radius about the centre of mass fitted with every polynomial of
// degree <= 4 in the direction (spherical harmonics l <= 4); deviation = RMS(fit − mean)/mean.
#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace tfsph::testing {

struct DropShape {
  size_t surface_particles = 0;
  double mean_radius = 0.0;
  double sphericity_deviation = 0.0;
};

inline DropShape drop_shape(const std::vector<double>& x, const std::vector<double>& normal, const std::vector<double>& mass) {
  const size_t n = mass.size();
  double c[3] = {0, 0, 0}, total = 0;
  for (size_t i = 0; i < n; ++i) {
    total += mass[i];
    for (int k = 0; k < 3; ++k) c[k] += mass[i] * x[3 * i + k];
  }
  for (double& v : c) v /= total;
  std::vector<size_t> surface;
  for (size_t i = 0; i < n; ++i)
    if (std::hypot(normal[3 * i], normal[3 * i + 1], normal[3 * i + 2]) > 0.6) surface.push_back(i);
  Eigen::MatrixXd A(static_cast<Eigen::Index>(surface.size()), 35);
  Eigen::VectorXd r(static_cast<Eigen::Index>(surface.size()));
  for (size_t s = 0; s < surface.size(); ++s) {
    const size_t i = surface[s];
    const double d[3] = {x[3 * i] - c[0], x[3 * i + 1] - c[1], x[3 * i + 2] - c[2]};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    r(static_cast<Eigen::Index>(s)) = len;
    int col = 0;
    for (int a = 0; a <= 4; ++a)
      for (int b = 0; a + b <= 4; ++b)
        for (int e = 0; a + b + e <= 4; ++e)
          A(static_cast<Eigen::Index>(s), col++) =
              std::pow(d[0] / len, a) * std::pow(d[1] / len, b) * std::pow(d[2] / len, e);
  }
  const Eigen::VectorXd coefficients = A.completeOrthogonalDecomposition().solve(r);
  const Eigen::VectorXd fit = A * coefficients;
  DropShape shape;
  shape.surface_particles = surface.size();
  shape.mean_radius = fit.mean();
  shape.sphericity_deviation = std::sqrt((fit.array() - shape.mean_radius).square().mean()) / shape.mean_radius;
  return shape;
}

// The standard deviations of positions (x, y, z per particle) along their principal axes, smallest
// first [m]: a flat patch (~0, a, a), a thread (~0, ~0, a), a round drop (a, a, a).
inline Eigen::Vector3d principal_spreads(const std::vector<double>& x) {
  const size_t n = x.size() / 3;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) mean += Eigen::Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
  mean /= static_cast<double>(n);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(x[3 * i], x[3 * i + 1], x[3 * i + 2]) - mean;
    covariance += d * d.transpose();
  }
  const Eigen::Vector3d variances = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance / static_cast<double>(n)).eigenvalues();
  return variances.cwiseMax(0.0).cwiseSqrt();
}

}  // namespace tfsph::testing
