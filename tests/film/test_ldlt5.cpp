// The curvature fit's hand-written 5×5 LDLT (film/ldlt5.hpp) against Eigen 3.4's
// LDLT<Matrix<double,5,5>, Lower>: the same bits for the solve whenever every pivot is > 0, and
// well_conditioned() only where Eigen's rcond() > 1e-10 (it may only say "certain" when it is).
// The matrices are those the fit builds: Σ w b bᵀ over random neighbours (b = u1, u2, ½u1², u1u2,
// ½u2²), plus exact ties, near-singular sets and plain random SPD ones.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstring>
#include <random>

#include "film/ldlt5.hpp"

namespace {

using Matrix5 = Eigen::Matrix<double, 5, 5>;
using Vector5 = Eigen::Matrix<double, 5, 1>;

// The fit's normal matrix of n neighbours at random tangent positions within the unit disk
// (coordinates scaled by H, as curvature.cpp does); `squash` flattens the neighbourhood towards
// a line (near-singular fits).
Matrix5 fit_matrix(std::mt19937_64& rng, int n, double squash) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), weight(0.1, 2.0);
  Matrix5 a = Matrix5::Zero();
  for (int k = 0; k < n; ++k) {
    const double u1 = u(rng), u2 = squash * u(rng), w = weight(rng);
    const double b[5] = {u1, u2, 0.5 * u1 * u1, u1 * u2, 0.5 * u2 * u2};
    for (int c = 0; c < 5; ++c)
      for (int r = c; r < 5; ++r) a(r, c) += (w * b[c]) * b[r];
  }
  return a;
}

struct Outcome {
  int compared = 0, short_path = 0;
};

void check(const Matrix5& a, const Vector5& rhs, Outcome& outcome) {
  double m[5][5] = {}, b[5], x[5];
  for (int r = 0; r < 5; ++r) {
    b[r] = rhs(r);
    for (int c = 0; c <= r; ++c) m[r][c] = a(r, c);
  }
  tfsph::detail::Ldlt5 f;
  if (!tfsph::detail::ldlt5_factor(m, f)) return;  // a pivot <= 0: the fit asks Eigen
  const Eigen::LDLT<Matrix5, Eigen::Lower> ldlt(a);
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  const Vector5 expected = ldlt.solve(rhs);
  tfsph::detail::ldlt5_solve(f, b, x);
  ++outcome.compared;
  ASSERT_EQ(std::memcmp(x, expected.data(), sizeof x), 0) << "solve differs from Eigen for\n" << a;
  if (tfsph::detail::well_conditioned(m, f)) {
    ++outcome.short_path;
    ASSERT_GT(ldlt.rcond(), 1e-10) << "well_conditioned() but Eigen's rcond() is not > 1e-10 for\n" << a;
  }
}

}  // namespace

TEST(Ldlt5, SameBitsAsEigenAndRcondBoundIsSafe) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Outcome outcome;
  for (int trial = 0; trial < 20000; ++trial) {
    Vector5 rhs;
    for (int r = 0; r < 5; ++r) rhs(r) = u(rng);
    // Fit matrices: typical (20–120 neighbours), few neighbours, and squashed towards a line
    // down to 1e-6 (rcond near and below the threshold, where the bound must say "ask Eigen").
    const double squash = (trial % 4 == 3) ? std::pow(10.0, -6.0 * (trial % 97) / 96.0) : 1.0;
    check(fit_matrix(rng, 5 + trial % 116, squash), rhs, outcome);
    // Exact ties between diagonal entries (the pivot choice takes the first largest).
    Matrix5 tie = Matrix5::Identity() * 2.0;
    tie(3, 1) = tie(1, 3) = 0.5 * u(rng);
    tie(4, 2) = tie(2, 4) = 0.25 * u(rng);
    check(tie, rhs, outcome);
    // Random SPD: G Gᵀ + δ I.
    Matrix5 g;
    for (int r = 0; r < 5; ++r)
      for (int c = 0; c < 5; ++c) g(r, c) = u(rng);
    const Matrix5 spd = g * g.transpose() + 1e-3 * Matrix5::Identity();
    check(spd, rhs, outcome);
    if (testing::Test::HasFatalFailure()) return;
  }
  // Most solves compared, and the bound takes most of them (it is what makes the fit cheap),
  // but not all (the squashed fits reach the threshold).
  EXPECT_GT(outcome.compared, 55000);
  EXPECT_GT(outcome.short_path, outcome.compared / 2);
  EXPECT_LT(outcome.short_path, outcome.compared);
}
