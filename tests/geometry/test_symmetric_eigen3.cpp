// symmetric_eigen3 must reproduce Eigen's SelfAdjointEigenSolver<Matrix3d> bit for bit (the film
// normals depend on it, and the regression digests with them): compared on random matrices of
// the kinds the plane fits meet (nearly flat covariances, spread to tiny and huge scales) and
// on degenerate ones (repeated eigenvalues, diagonal and tridiagonal input, rank 1, zero).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <random>

#include "geometry/plane_fit.hpp"

using namespace tfsph;

namespace {

// One random symmetric matrix (lower triangle xx, yx, zx, yy, zy, zz) of kind `kind`.
void random_matrix(std::mt19937_64& rng, int kind, double m[6]) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  switch (kind) {
    case 0:  // dense, every entry normal
      for (int k = 0; k < 6; ++k) m[k] = g(rng);
      break;
    case 1: {  // covariance of a nearly flat point set: R diag(a, b, ε) Rᵀ, ε down to 1e-16
      Eigen::Matrix3d r = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
      const double e = std::pow(10.0, -16.0 * u(rng));
      Eigen::Vector3d d(1.0 + u(rng), 1.0 + (rng() % 4 == 0 ? 0.0 : u(rng)), e);  // sometimes a = b
      Eigen::Matrix3d a = r * d.asDiagonal() * r.transpose();
      m[0] = a(0, 0), m[1] = a(1, 0), m[2] = a(2, 0), m[3] = a(1, 1), m[4] = a(2, 1), m[5] = a(2, 2);
      break;
    }
    case 2:  // zx = 0 (the tridiagonalisation's shortcut) or tridiagonal already
      for (int k = 0; k < 6; ++k) m[k] = g(rng);
      m[2] = rng() % 2 ? 0.0 : 1e-160 * g(rng);
      if (rng() % 2) m[1] = 0.0;
      break;
    case 3:  // small integers: exact ties between entries and eigenvalues
      for (int k = 0; k < 6; ++k) m[k] = static_cast<double>(static_cast<int>(rng() % 5) - 2);
      break;
    case 4: {  // rank 1 and multiples of the identity
      const double v[3] = {g(rng), g(rng), g(rng)};
      const double s = rng() % 2 ? 1.0 : 0.0;
      m[0] = v[0] * v[0] * s + (1 - s) * v[0], m[1] = v[1] * v[0] * s, m[2] = v[2] * v[0] * s;
      m[3] = v[1] * v[1] * s + (1 - s) * v[0], m[4] = v[2] * v[1] * s, m[5] = v[2] * v[2] * s + (1 - s) * v[0];
      break;
    }
    default: {  // dense at a random scale 1e-300 .. 1e300
      const double scale = std::pow(10.0, 600.0 * u(rng) - 300.0);
      for (int k = 0; k < 6; ++k) m[k] = scale * g(rng);
      break;
    }
  }
}

// Eigen on the same matrix; true when every output bit is the same.
bool same_as_eigen(const double m[6]) {
  Eigen::Matrix3d a;
  a << m[0], m[1], m[2], m[1], m[3], m[4], m[2], m[4], m[5];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(a);
  double values[3], vectors[9];
  const bool converged = symmetric_eigen3(m, values, vectors);
  if (converged != (solver.info() == Eigen::Success)) return false;
  if (!converged) return true;
  return std::memcmp(values, solver.eigenvalues().data(), sizeof values) == 0 &&
         std::memcmp(vectors, solver.eigenvectors().data(), sizeof vectors) == 0;
}

}  // namespace

TEST(SymmetricEigen3, BitwiseEqualToEigen) {
  // 300,000 matrices by default (~0.5 s); TFSPH_EIGEN3_MATRICES sets another count (the change
  // was checked on 20 M).
  long n = 300000;
  if (const char* s = std::getenv("TFSPH_EIGEN3_MATRICES")) n = std::atol(s);
  std::mt19937_64 rng(3);
  for (long i = 0; i < n; ++i) {
    double m[6];
    random_matrix(rng, static_cast<int>(i % 6), m);
    ASSERT_TRUE(same_as_eigen(m)) << "matrix " << i << ": " << m[0] << " " << m[1] << " " << m[2] << " " << m[3]
                                  << " " << m[4] << " " << m[5];
  }
  const double zero[6] = {0, 0, 0, 0, 0, 0}, identity[6] = {1, 0, 0, 1, 0, 1}, tiny[6] = {5e-324, 0, 5e-324, 0, 0, 1e-320};
  EXPECT_TRUE(same_as_eigen(zero));
  EXPECT_TRUE(same_as_eigen(identity));
  EXPECT_TRUE(same_as_eigen(tiny));
}

// The plane fit still finds the plane: points on z = 0.1 x (plus one off-plane pair below the
// threshold of a line) give the normal (−0.1, 0, 1)/|·| to round-off.
TEST(SymmetricEigen3, PlaneFitNormal) {
  PlaneFitAccumulator fit;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) {
      const double d[3] = {0.5 * i, 0.5 * j, 0.05 * i};
      fit.add(d, 1.0 + 0.1 * (i * i + j * j));
    }
  double n[3];
  ASSERT_TRUE(fit.normal(n));
  const double s = n[2] < 0 ? -1.0 : 1.0, norm = std::sqrt(1.01);
  // 1e-14: a few ulps of the O(1) eigenvector through the scaling and three QR rotations.
  EXPECT_NEAR(s * n[0], -0.1 / norm, 1e-14);
  EXPECT_NEAR(s * n[1], 0.0, 1e-14);
  EXPECT_NEAR(s * n[2], 1.0 / norm, 1e-14);
  // Points on a line: no normal.
  PlaneFitAccumulator line;
  for (int i = 0; i < 5; ++i) {
    const double d[3] = {1.0 * i, 2.0 * i, -1.0 * i};
    line.add(d, 1.0);
  }
  EXPECT_FALSE(line.normal(n));
}
