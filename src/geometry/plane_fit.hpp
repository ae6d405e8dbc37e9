#pragma once
// Weighted principal-component plane fit (paper §7, "PCA-based method" of Wang et al. 2020;
// decisions.md item 5): the normal is the eigenvector of the smallest eigenvalue of the weighted
// covariance of the points about their weighted centroid.
#include <cstddef>

namespace tfsph {

// Accumulates weighted first and second moments of offsets d (points relative to a nearby
// origin, which keeps the covariance free of cancellation). Adding in a fixed order gives a
// bitwise reproducible result.
class PlaneFitAccumulator {
 public:
  void add(const double d[3], double weight);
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
