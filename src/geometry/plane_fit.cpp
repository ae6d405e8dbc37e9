#include "geometry/plane_fit.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace tfsph {

void PlaneFitAccumulator::add(const double d[3], double weight) {
  ++count_;
  weight_ += weight;
  for (int k = 0; k < 3; ++k) first_[k] += weight * d[k];
  second_[0] += weight * d[0] * d[0];
  second_[1] += weight * d[0] * d[1];
  second_[2] += weight * d[0] * d[2];
  second_[3] += weight * d[1] * d[1];
  second_[4] += weight * d[1] * d[2];
  second_[5] += weight * d[2] * d[2];
}

PlaneFitAccumulator PlaneFitAccumulator::from_sums(size_t count, double weight, const double first[3],
                                                  const double second[6]) {
  PlaneFitAccumulator fit;
  fit.count_ = count;
  fit.weight_ = weight;
  for (int k = 0; k < 3; ++k) fit.first_[k] = first[k];
  for (int k = 0; k < 6; ++k) fit.second_[k] = second[k];
  return fit;
}

void PlaneFitAccumulator::centroid(double c[3]) const {
  for (int k = 0; k < 3; ++k) c[k] = weight_ > 0.0 ? first_[k] / weight_ : 0.0;
}

bool PlaneFitAccumulator::normal(double n[3]) const {
  if (count_ < 3 || !(weight_ > 0.0)) return false;
  double c[3];
  centroid(c);
  // Covariance about the centroid: E[d dᵀ] − c cᵀ.
  Eigen::Matrix3d cov;
  cov(0, 0) = second_[0] / weight_ - c[0] * c[0];
  cov(0, 1) = second_[1] / weight_ - c[0] * c[1];
  cov(0, 2) = second_[2] / weight_ - c[0] * c[2];
  cov(1, 1) = second_[3] / weight_ - c[1] * c[1];
  cov(1, 2) = second_[4] / weight_ - c[1] * c[2];
  cov(2, 2) = second_[5] / weight_ - c[2] * c[2];
  cov(1, 0) = cov(0, 1);
  cov(2, 0) = cov(0, 2);
  cov(2, 1) = cov(1, 2);
  if (!cov.allFinite()) return false;
  // The iterative solver (not computeDirect) is accurate for the tiny smallest eigenvalue of a
  // nearly flat neighbourhood. Eigenvalues come sorted ascending.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::Vector3d lambda = solver.eigenvalues();
  // A line (two vanishing eigenvalues) has no unique normal.
  if (!(lambda(1) > 1e-12 * lambda(2))) return false;
  const Eigen::Vector3d v = solver.eigenvectors().col(0).normalized();
  n[0] = v(0);
  n[1] = v(1);
  n[2] = v(2);
  return std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]);
}

}  // namespace tfsph
