#pragma once
// Weighted principal-component plane fit (paper §7, "PCA-based method" of Wang et al. 2020;
// decisions.md item 5): the normal is the eigenvector of the smallest eigenvalue of the weighted
// covariance of the points about their weighted centroid.
#include <cstddef>

namespace tfsph {

// The eigen decomposition of a symmetric 3×3 matrix (its lower triangle: xx, yx, zx, yy, zy, zz)
// exactly as Eigen 3.4's SelfAdjointEigenSolver<Matrix3d>(a) computes it, operation for
// operation, so bitwise the same (scaled to [−1, 1], the 3×3 Householder tridiagonalisation,
// implicit QR steps with Wilkinson shifts, the ascending sort), without Eigen's dynamic-size
// loops. Eigenvalues ascending in `values`, eigenvectors as the columns of `vectors`
// (column-major). Returns false where Eigen reports NoConvergence (values and vectors are then
// unspecified). tests/geometry/test_symmetric_eigen3.cpp compares it with the installed Eigen.
bool symmetric_eigen3(const double lower[6], double values[3], double vectors[9]);

// Accumulates weighted first and second moments of offsets d (points relative to a nearby
// origin, which keeps the covariance free of cancellation). Adding in a fixed order gives a
// bitwise reproducible result.
class PlaneFitAccumulator {
 public:
  void add(const double d[3], double weight) {  // inline: the normals add the self term and the tail of each list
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
  // An accumulator holding these sums, as add() leaves them (count points, Σ w, Σ w d, and
  // Σ (w d_a) d_b in the order xx, xy, xz, yy, yz, zz), for loops that accumulate them themselves.
  static PlaneFitAccumulator from_sums(size_t count, double weight, const double first[3], const double second[6]);
  size_t count() const { return count_; }
  double weight() const { return weight_; }
  // Unit normal of the best plane. Returns false (and leaves n alone) when the points do not
  // define a plane: fewer than 3 points, zero weight, or all points (nearly) on one line.
  bool normal(double n[3]) const;
  // Weighted centroid of the offsets (zero when empty).
  void centroid(double c[3]) const;

 private:
  size_t count_ = 0;
  double weight_ = 0.0;
  double first_[3] = {0.0, 0.0, 0.0};
  double second_[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};  // xx, xy, xz, yy, yz, zz
};

}  // namespace tfsph
