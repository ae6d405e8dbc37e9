#pragma once
// The 5×5 solve of the curvature fit's normal equations (film/curvature.cpp), apart so that
// tests/film/test_ldlt5.cpp can hold it to Eigen bit for bit.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace tfsph::detail {

// Eigen's LDLT<Matrix5d, Lower> (compute and solve), written out operation for operation for the
// case every pivot is > 0, so the fit costs ~1/5 of Eigen's dynamic-block loops and gives the same
// bits (checked against Eigen on 2 M random normal matrices, with exact ties between diagonal
// entries, by a development harness; and by every deck's regression digest). Eigen 3.4's order:
// the pivot is the first largest |diagonal|; the Schur updates sum their products left to right,
// starting from the first product; the unrolled triangular solves sum each row as a halving tree
// (L, strided rows) or in two-lane packets (Lᵀ, contiguous rows).
struct Ldlt5 {
  double m[5][5];  // m[r][c] for r >= c: unit L below the diagonal, D on it
  int t[5];        // transpositions
};

// False when a pivot is not > 0 (the caller then asks Eigen, which handles those cases).
inline bool ldlt5_factor(const double a[5][5], Ldlt5& f) {
  double(&m)[5][5] = f.m;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c <= r; ++c) m[r][c] = a[r][c];
  for (int k = 0; k < 5; ++k) {
    int big = k;
    double best = std::fabs(m[k][k]);
    for (int i = k + 1; i < 5; ++i)
      if (std::fabs(m[i][i]) > best) {
        best = std::fabs(m[i][i]);
        big = i;
      }
    f.t[k] = big;
    if (big != k) {
      for (int j = 0; j < k; ++j) std::swap(m[k][j], m[big][j]);
      for (int i = big + 1; i < 5; ++i) std::swap(m[i][k], m[i][big]);
      std::swap(m[k][k], m[big][big]);
      for (int i = k + 1; i < big; ++i) std::swap(m[i][k], m[big][i]);
    }
    if (k > 0) {
      double temp[5];
      for (int j = 0; j < k; ++j) temp[j] = m[j][j] * m[k][j];
      double s = m[k][0] * temp[0];
      for (int j = 1; j < k; ++j) s = s + m[k][j] * temp[j];
      m[k][k] -= s;
      for (int i = k + 1; i < 5; ++i) {
        double c = m[i][0] * temp[0];
        for (int j = 1; j < k; ++j) c = c + m[i][j] * temp[j];
        m[i][k] -= c;
      }
    }
    const double d = m[k][k];
    if (!(d > 0.0)) return false;
    for (int i = k + 1; i < 5; ++i) m[i][k] /= d;
  }
  return true;
}

// x = A⁻¹ b as LDLT::solve.
inline void ldlt5_solve(const Ldlt5& f, const double b[5], double x[5]) {
  const double(&m)[5][5] = f.m;
  double y[5];
  for (int i = 0; i < 5; ++i) y[i] = b[i];
  for (int k = 0; k < 5; ++k) std::swap(y[k], y[f.t[k]]);
  y[1] -= m[1][0] * y[0];
  y[2] -= m[2][0] * y[0] + m[2][1] * y[1];
  y[3] -= m[3][0] * y[0] + (m[3][1] * y[1] + m[3][2] * y[2]);
  y[4] -= (m[4][0] * y[0] + m[4][1] * y[1]) + (m[4][2] * y[2] + m[4][3] * y[3]);
  for (int i = 0; i < 5; ++i) {
    if (std::fabs(m[i][i]) > std::numeric_limits<double>::min())
      y[i] /= m[i][i];
    else
      y[i] = 0.0;
  }
  y[3] -= m[4][3] * y[4];
  y[2] -= m[3][2] * y[3] + m[4][2] * y[4];
  y[1] -= (m[2][1] * y[2] + m[3][1] * y[3]) + m[4][1] * y[4];
  y[0] -= (m[1][0] * y[1] + m[3][0] * y[3]) + (m[2][0] * y[2] + m[4][0] * y[4]);
  for (int k = 4; k >= 0; --k) std::swap(y[k], y[f.t[k]]);
  for (int i = 0; i < 5; ++i) x[i] = y[i];
}

// True when Eigen's ldlt.rcond() > 1e-10 is certain without running its estimate: rcond() =
// (1/est)/‖A‖₁, where est, the Hager–Higham estimate of ‖A⁻¹‖₁, is ‖A⁻¹y‖₁/‖y‖₁ for some y (up to
// rounding of relative size cond·ε), so est ≤ ‖A⁻¹‖₁ ≤ ‖L⁻¹‖_∞ ‖D⁻¹‖₁ ‖L⁻¹‖₁ for A = Pᵀ L D Lᵀ P.
// A bound 4× inside the threshold makes the test's outcome certain; false means "ask Eigen", so
// the decision, and every result, is the one rcond() gives.
inline bool well_conditioned(const double a[5][5], const Ldlt5& f) {
  double norm_a = 0.0;  // ‖A‖₁ from the lower triangle, as LDLT::compute
  for (int c = 0; c < 5; ++c) {
    double sum = 0.0;
    for (int r = c; r < 5; ++r) sum += std::fabs(a[r][c]);
    for (int k = 0; k < c; ++k) sum += std::fabs(a[c][k]);
    norm_a = std::max(norm_a, sum);
  }
  double inv_d = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double d = std::fabs(f.m[k][k]);
    if (!(d > 0.0)) return false;
    inv_d = std::max(inv_d, 1.0 / d);
  }
  // L⁻¹ column by column (forward substitution), its column sums (‖·‖₁) and row sums (‖·‖_∞).
  double row_sum[5] = {}, norm_1 = 0.0;
  for (int c = 0; c < 5; ++c) {
    double y[5];
    y[c] = 1.0;
    double column = 1.0;
    for (int r = c + 1; r < 5; ++r) {
      double v = 0.0;
      for (int k = c; k < r; ++k) v -= f.m[r][k] * y[k];
      y[r] = v;
      column += std::fabs(v);
      row_sum[r] += std::fabs(v);
    }
    row_sum[c] += 1.0;
    norm_1 = std::max(norm_1, column);
  }
  double norm_inf = 0.0;
  for (double v : row_sum) norm_inf = std::max(norm_inf, v);
  return norm_a * norm_1 * norm_inf * inv_d < 0.25e10;  // false for NaN
}

}  // namespace tfsph::detail
