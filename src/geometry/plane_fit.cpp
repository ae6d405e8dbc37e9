#include "geometry/plane_fit.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace tfsph {

namespace {

// JacobiRotation<double>::makeGivens(p, q) (real case, r not asked for).
inline void make_givens(double p, double q, double& c, double& s) {
  if (q == 0.0) {
    c = p < 0.0 ? -1.0 : 1.0;
    s = 0.0;
  } else if (p == 0.0) {
    c = 0.0;
    s = q < 0.0 ? 1.0 : -1.0;
  } else if (std::abs(p) > std::abs(q)) {
    const double t = q / p;
    double u = std::sqrt(1.0 + t * t);
    if (p < 0.0) u = -u;
    c = 1.0 / u;
    s = -t * c;
  } else {
    const double t = p / q;
    double u = std::sqrt(1.0 + t * t);
    if (q < 0.0) u = -u;
    s = -1.0 / u;
    c = -t * s;
  }
}

// numext::hypot (positive_real_hypot of the absolute values); the arguments are finite here.
inline double eigen_hypot(double a, double b) {
  const double x = std::abs(a), y = std::abs(b);
  const double p = std::max(x, y);
  if (p == 0.0) return 0.0;
  const double qp = std::min(y, x) / p;
  return p * std::sqrt(1.0 + qp * qp);
}

// The state of the QR iteration: diagonal d, subdiagonal e, eigenvectors q (column-major).
// Indexed only by compile-time constants, so the compiler keeps it in registers.
struct Tridiagonal {
  double d[3], e[2], q[9];
};

// Step k of internal::tridiagonal_qr_step on the block start..end: the Givens rotation of (x, z),
// T = Gᵀ T G, the bulge chased one place down, and q.applyOnTheRight(k, k + 1, rot).
template <int K, int Start, int End>
inline void chase(Tridiagonal& t, double& x, double& z) {
  double c, s;
  make_givens(x, z, c, s);
  double* d = t.d;
  double* e = t.e;
  const double sdk = s * d[K] + c * e[K];
  const double dkp1 = s * e[K] + c * d[K + 1];
  d[K] = c * (c * d[K] - s * e[K]) - s * (c * e[K] - s * d[K + 1]);
  d[K + 1] = s * sdk + c * dkp1;
  e[K] = c * sdk - s * dkp1;
  if constexpr (K > Start) e[K - 1] = c * e[K - 1] - s * z;
  x = e[K];
  if constexpr (K < End - 1) {
    z = -s * e[K + 1];
    e[K + 1] = c * e[K + 1];
  }
  // apply_rotation_in_the_plane with rot.transpose() = (c, −s); skipped for the identity.
  const double ts = -s;
  if (c == 1.0 && ts == 0.0) return;
  for (int i = 0; i < 3; ++i) {
    const double xi = t.q[3 * K + i], yi = t.q[3 * (K + 1) + i];
    t.q[3 * K + i] = c * xi + ts * yi;
    t.q[3 * (K + 1) + i] = -ts * xi + c * yi;
  }
}

// internal::tridiagonal_qr_step: one implicit symmetric QR step with Wilkinson shift on the
// block Start..End.
template <int Start, int End>
inline void qr_step(Tridiagonal& t) {
  const double td = (t.d[End - 1] - t.d[End]) * 0.5;
  const double e = t.e[End - 1];
  double mu = t.d[End];
  if (td == 0.0) {
    mu -= std::abs(e);
  } else if (e != 0.0) {
    const double e2 = e * e;
    const double h = eigen_hypot(td, e);
    if (e2 == 0.0)
      mu -= e / ((td + (td > 0.0 ? h : -h)) / e);
    else
      mu -= e2 / (td + (td > 0.0 ? h : -h));
  }
  double x = t.d[Start] - mu;
  double z = t.e[Start];
  if (z == 0.0) return;
  chase<Start, Start, End>(t, x, z);
  if constexpr (End - Start == 2) {
    if (z == 0.0) return;
    chase<Start + 1, Start, End>(t, x, z);
  }
}

// computeFromTridiagonal_impl's test: a negligible subdiagonal entry becomes 0.
inline void deflate(double& e, double d0, double d1) {
  if (std::abs(e) < std::numeric_limits<double>::min()) {
    e = 0.0;
  } else {
    const double scaled = (1.0 / std::numeric_limits<double>::epsilon()) * e;
    if (scaled * scaled <= (std::abs(d0) + std::abs(d1))) e = 0.0;
  }
}

inline void swap_columns(double* q, int a, int b) {
  for (int r = 0; r < 3; ++r) std::swap(q[3 * a + r], q[3 * b + r]);
}

}  // namespace

bool symmetric_eigen3(const double lower[6], double values[3], double vectors[9]) {
  // compute(): map the coefficients to [−1, 1] (the zero upper triangle counts in the maximum).
  double scale = 0.0;
  for (int k = 0; k < 6; ++k) scale = std::max(scale, std::abs(lower[k]));
  if (scale == 0.0) scale = 1.0;
  const double m00 = lower[0] / scale, m10 = lower[1] / scale, m20 = lower[2] / scale;
  const double m11 = lower[3] / scale, m21 = lower[4] / scale, m22 = lower[5] / scale;
  // tridiagonalization_inplace_selector<Matrix3d, 3, false> with the Householder matrix.
  Tridiagonal t;
  t.d[0] = m00;
  const double v1norm2 = m20 * m20;
  if (v1norm2 <= std::numeric_limits<double>::min()) {
    t.d[1] = m11;
    t.d[2] = m22;
    t.e[0] = m10;
    t.e[1] = m21;
    for (int k = 0; k < 9; ++k) t.q[k] = (k % 4 == 0) ? 1.0 : 0.0;
  } else {
    const double beta = std::sqrt(m10 * m10 + v1norm2);
    const double inv_beta = 1.0 / beta;
    const double m01 = m10 * inv_beta;
    const double m02 = m20 * inv_beta;
    const double qq = 2.0 * m01 * m21 + m02 * (m22 - m11);
    t.d[1] = m11 + m02 * qq;
    t.d[2] = m22 - m02 * qq;
    t.e[0] = beta;
    t.e[1] = m21 - m01 * qq;
    // Column-major [[1, 0, 0], [0, m01, m02], [0, m02, −m01]].
    t.q[0] = 1.0, t.q[1] = 0.0, t.q[2] = 0.0;
    t.q[3] = 0.0, t.q[4] = m01, t.q[5] = m02;
    t.q[6] = 0.0, t.q[7] = m02, t.q[8] = -m01;
  }
  // computeFromTridiagonal_impl: deflate the subdiagonal entries start..end−1, shrink the block
  // from the end, then one QR step on the last unreduced block (start, end).
  constexpr int kMaxIterations = 30 * 3;
  int end = 2, start = 0, iter = 0;
  while (end > 0) {
    if (start <= 0 && 0 < end) deflate(t.e[0], t.d[0], t.d[1]);
    if (start <= 1 && 1 < end) deflate(t.e[1], t.d[1], t.d[2]);
    if (end == 2 && t.e[1] == 0.0) end = 1;
    if (end == 1 && t.e[0] == 0.0) end = 0;
    if (end <= 0) break;
    ++iter;
    if (iter > kMaxIterations) break;
    start = (end == 2 && t.e[0] != 0.0) ? 0 : end - 1;
    if (end == 2)
      start == 0 ? qr_step<0, 2>(t) : qr_step<1, 2>(t);
    else
      qr_step<0, 1>(t);
  }
  if (iter > kMaxIterations) return false;
  // Sort ascending (minCoeff: the first smallest of the rest), swapping the columns along.
  int k = 0;
  if (t.d[1] < t.d[0]) k = 1;
  if (t.d[2] < t.d[k == 0 ? 0 : 1]) k = 2;
  if (k == 1) {
    std::swap(t.d[0], t.d[1]);
    swap_columns(t.q, 0, 1);
  } else if (k == 2) {
    std::swap(t.d[0], t.d[2]);
    swap_columns(t.q, 0, 2);
  }
  if (t.d[2] < t.d[1]) {
    std::swap(t.d[1], t.d[2]);
    swap_columns(t.q, 1, 2);
  }
  for (int j = 0; j < 3; ++j) values[j] = t.d[j] * scale;
  for (int j = 0; j < 9; ++j) vectors[j] = t.q[j];
  return true;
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
  // Covariance about the centroid: E[d dᵀ] − c cᵀ (lower triangle).
  const double cov[6] = {second_[0] / weight_ - c[0] * c[0], second_[1] / weight_ - c[0] * c[1],
                         second_[2] / weight_ - c[0] * c[2], second_[3] / weight_ - c[1] * c[1],
                         second_[4] / weight_ - c[1] * c[2], second_[5] / weight_ - c[2] * c[2]};
  for (double a : cov)
    if (!std::isfinite(a)) return false;
  // Eigen's iterative solver (not computeDirect, which is inaccurate for the tiny smallest
  // eigenvalue of a nearly flat neighbourhood), written out: the same bits at ~1/4 of the cost.
  double lambda[3];
  Eigen::Matrix3d vectors;
  const bool converged = symmetric_eigen3(cov, lambda, vectors.data());
  if (!converged) return false;
  // A line (two vanishing eigenvalues) has no unique normal.
  if (!(lambda[1] > 1e-12 * lambda[2])) return false;
  const Eigen::Matrix3d& eigenvectors = vectors;
  const Eigen::Vector3d v = eigenvectors.col(0).normalized();
  n[0] = v(0);
  n[1] = v(1);
  n[2] = v(2);
  return std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]);
}

}  // namespace tfsph
