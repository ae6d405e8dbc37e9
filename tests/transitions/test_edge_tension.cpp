// The free-edge tension (film/edge_tension.hpp) on a flat square lattice with a straight edge:
// the outer row has the calibrated offset, rows further in carry no force, and the force per
// unit edge length summed over the band is 2γ, pointing into the film.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "film/edge_tension.hpp"
#include "neighbors/cell_list.hpp"

namespace tfsph {
namespace {

TEST(EdgeTension, StraightEdgeGetsTwoGammaPerLength) {
  // Lattice x in [0, 40), y in [0, 20) with spacing 1: edges at y = 0 (and the other three).
  const int nx = 40, ny = 20;
  const double dx = 1.0, H = 4.0 * dx, gamma = 0.03, h0 = 1e-3, rho = 1000.0;
  std::vector<double> x, n, V, m, h, b;
  std::vector<std::uint64_t> ids;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      x.insert(x.end(), {i * dx, j * dx, 0.0});
      n.insert(n.end(), {0.0, 0.0, 1.0});
      V.push_back(h0 * dx * dx);
      m.push_back(rho * h0 * dx * dx);
      h.push_back(h0);  // uniform: the edge test must not rely on a height deficit
      b.push_back(0.0);
      ids.push_back(ids.size());
    }
  const size_t N = V.size();
  const NeighborList nl = build_neighbor_list(x, N, ids, H);
  const FilmNeighborRule rule{H, 0.2};
  std::vector<double> e(N), g(N, gamma), a(3 * N, 0.0);
  edge_offset(N, x.data(), n.data(), V.data(), h.data(), nl, rule, e.data());
  const double e_edge = straight_edge_offset(4.0);
  auto at = [&](int i, int j) { return static_cast<size_t>(j * nx + i); };
  // Middle of the y = 0 edge: the calibrated value; 5 rows in: nothing.
  EXPECT_NEAR(e[at(20, 0)], e_edge, 1e-12);
  EXPECT_LT(e[at(20, 1)], 0.5 * e_edge);
  EXPECT_NEAR(e[at(20, 5)], 0.0, 1e-12);
  add_edge_tension(N, x.data(), n.data(), V.data(), m.data(), h.data(), g.data(), b.data(), nl, rule, 0.5, 4.0, a.data());
  // Force per unit length across the y = 0 edge at x = 20: Σ_j 2m a_y over the column (length dx).
  double force = 0.0;
  for (int j = 0; j < ny / 2; ++j) {
    force += 2.0 * m[at(20, j)] * a[3 * at(20, j) + 1];
    // By the lattice's symmetry about x = 20, up to the round-off of the neighbour sums.
    EXPECT_NEAR(a[3 * at(20, j) + 0], 0.0, 1e-12 * gamma / m[0]);
    EXPECT_EQ(a[3 * at(20, j) + 2], 0.0);  // in plane
  }
  EXPECT_NEAR(force / dx, 2.0 * gamma, 1e-12 * gamma);  // only the outer row, weight 1: exact
  // The interior has no force.
  EXPECT_EQ(a[3 * at(20, 10) + 1], 0.0);
}

}  // namespace
}  // namespace tfsph
