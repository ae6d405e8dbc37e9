// Tangent frames and the PCA plane fit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/random.hpp"
#include "geometry/local_frame.hpp"
#include "geometry/plane_fit.hpp"

namespace {

using namespace tfsph;

void random_unit(const CounterRandom& rng, std::uint64_t id, double n[3]) {
  const double z = 1.0 - 2.0 * rng.uniform(id, 0, RandomStream::kTest, 0);
  const double phi = 2.0 * std::numbers::pi * rng.uniform(id, 0, RandomStream::kTest, 1);
  const double rho = std::sqrt(1.0 - z * z);
  n[0] = rho * std::cos(phi);
  n[1] = rho * std::sin(phi);
  n[2] = z;
}

void expect_right_handed_frame(const double n[3]) {
  double e1[3], e2[3], c[3];
  tangent_basis(n, e1, e2);
  // Orthonormal to round-off: a few ulps of 1.
  EXPECT_NEAR(vec3::dot(e1, e1), 1.0, 1e-14);
  EXPECT_NEAR(vec3::dot(e2, e2), 1.0, 1e-14);
  EXPECT_NEAR(vec3::dot(e1, e2), 0.0, 1e-14);
  EXPECT_NEAR(vec3::dot(e1, n), 0.0, 1e-14);
  EXPECT_NEAR(vec3::dot(e2, n), 0.0, 1e-14);
  vec3::cross(e1, e2, c);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[k], n[k], 1e-14) << "e1 × e2 must be n";
}

TEST(TangentBasis, OrthonormalRightHanded) {
  const CounterRandom rng(7);
  for (std::uint64_t id = 0; id < 2000; ++id) {
    double n[3];
    random_unit(rng, id, n);
    expect_right_handed_frame(n);
  }
  // Poles and the branch at n_z = 0, and just below the south pole where 1/(sign + n_z) is largest.
  const double special[][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0, -1, 0}, {0.6, 0.8, -0.0}};
  for (const auto& n : special) expect_right_handed_frame(n);
  double near_south[3] = {1e-9, -2e-9, -1.0};
  vec3::normalize(near_south);
  expect_right_handed_frame(near_south);
}

TEST(TangentBasis, DeterministicFunctionOfNormal) {
  const double n[3] = {0.48, -0.6, 0.64};
  double a1[3], a2[3], b1[3], b2[3];
  tangent_basis(n, a1, a2);
  tangent_basis(n, b1, b2);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a1[k], b1[k]);
    EXPECT_EQ(a2[k], b2[k]);
  }
}

TEST(TangentBasis, TangentialPart) {
  const double n[3] = {0.0, 0.6, 0.8};
  const double r[3] = {1.0, 2.0, 3.0};
  double t[3];
  tangential_part(r, n, t);
  EXPECT_NEAR(vec3::dot(t, n), 0.0, 1e-15);
  // |r|² = |r~|² + (r·n)²
  EXPECT_NEAR(tangential_distance(r, n) * tangential_distance(r, n) + std::pow(vec3::dot(r, n), 2), 14.0, 1e-13);
}

TEST(PlaneFit, ExactForPointsOnAPlane) {
  const CounterRandom rng(3);
  double n_true[3] = {0.2, -0.3, 0.9};
  vec3::normalize(n_true);
  double e1[3], e2[3];
  tangent_basis(n_true, e1, e2);
  PlaneFitAccumulator fit;
  for (std::uint64_t k = 0; k < 40; ++k) {
    const double a = rng.uniform(k, 0, RandomStream::kTest, 0) - 0.5, b = rng.uniform(k, 0, RandomStream::kTest, 1) - 0.5;
    const double d[3] = {a * e1[0] + b * e2[0] + 0.1 * n_true[0], a * e1[1] + b * e2[1] + 0.1 * n_true[1],
                         a * e1[2] + b * e2[2] + 0.1 * n_true[2]};
    fit.add(d, 0.5 + rng.uniform(k, 0, RandomStream::kTest, 2));
  }
  double n[3];
  ASSERT_TRUE(fit.normal(n));
  EXPECT_NEAR(std::fabs(vec3::dot(n, n_true)), 1.0, 1e-14);
  EXPECT_NEAR(vec3::norm(n), 1.0, 1e-15);
}

TEST(PlaneFit, RejectsDegenerateSets) {
  double n[3] = {9, 9, 9};
  PlaneFitAccumulator two;
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0};
  two.add(a, 1.0);
  two.add(b, 1.0);
  EXPECT_FALSE(two.normal(n));
  PlaneFitAccumulator line;
  for (int k = 0; k < 10; ++k) {
    const double d[3] = {0.1 * k, 0.2 * k, -0.05 * k};
    line.add(d, 1.0);
  }
  EXPECT_FALSE(line.normal(n));
  EXPECT_EQ(n[0], 9);  // untouched
  PlaneFitAccumulator zero_weight;
  for (int k = 0; k < 5; ++k) {
    const double d[3] = {std::cos(k), std::sin(k), 0};
    zero_weight.add(d, 0.0);
  }
  EXPECT_FALSE(zero_weight.normal(n));
}

}  // namespace
