#pragma once
// The film neighbour rule shared by every film pass (film_common contract; decisions.md item 4):
// j is a film neighbour of i when |x_j − x_i| < H (3D distance, H = support radius) and
// n_i·n_j >= min_normal_dot, which keeps the two sides of a thin neck or a folded sheet apart.
// The authors use min_normal_dot = 0.2 (reference-code.md §1.3).
namespace tfsph {

struct FilmNeighborRule {
  double support;         // H = kernel_radius × spacing [m]
  double min_normal_dot;  // lowest accepted n_i·n_j; −1 accepts every orientation
};

inline bool is_film_neighbor(const FilmNeighborRule& rule, const double* xi, const double* ni, const double* xj,
                             const double* nj) {
  const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
  if (!(dx * dx + dy * dy + dz * dz < rule.support * rule.support)) return false;
  return ni[0] * nj[0] + ni[1] * nj[1] + ni[2] * nj[2] >= rule.min_normal_dot;
}

}  // namespace tfsph
