// The cross-species query against brute force: same members, ascending id of B, for random
// clouds with the B ids shuffled (ghosts and owned mixed), and the ghost-layer bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "neighbors/cross_neighbors.hpp"

namespace tfsph {
namespace {

TEST(CrossNeighbors, MatchesBruteForceInAscendingId) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const size_t na = 300, na_owned = 250, nb = 500;
  std::vector<double> xa(3 * na), xb(3 * nb);
  for (double& v : xa) v = u(rng);
  for (double& v : xb) v = u(rng);
  std::vector<std::uint64_t> ids(nb);
  std::iota(ids.begin(), ids.end(), std::uint64_t{1} << 62);
  std::shuffle(ids.begin(), ids.end(), rng);
  for (double radius : {0.05, 0.2, 0.7}) {
    const NeighborList list = build_cross_neighbor_list(xa, na_owned, xb, ids, radius);
    ASSERT_EQ(list.n_particles(), na_owned);
    for (size_t i = 0; i < na_owned; ++i) {
      std::vector<std::uint32_t> expected;
      for (size_t j = 0; j < nb; ++j) {
        double d2 = 0.0;
        for (int k = 0; k < 3; ++k) d2 += (xb[3 * j + k] - xa[3 * i + k]) * (xb[3 * j + k] - xa[3 * i + k]);
        if (d2 < radius * radius) expected.push_back(static_cast<std::uint32_t>(j));
      }
      std::sort(expected.begin(), expected.end(), [&](auto a, auto b) { return ids[a] < ids[b]; });
      const auto got = list.of(i);
      ASSERT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), expected) << "particle " << i << " radius " << radius;
    }
  }
}

TEST(CrossNeighbors, EmptySpecies) {
  std::vector<double> xa = {0, 0, 0}, xb;
  std::vector<std::uint64_t> ids;
  const NeighborList list = build_cross_neighbor_list(xa, 1, xb, ids, 1.0);
  EXPECT_EQ(list.of(0).size(), 0u);
  const NeighborList none = build_cross_neighbor_list(xb, 0, xa, std::vector<std::uint64_t>{5}, 1.0);
  EXPECT_EQ(none.n_particles(), 0u);
}

TEST(CrossNeighbors, GhostLayerBound) {
  // B's layer is H_B(1 + s) wide at the build; B drifts s H_B/2, owned A s H_A/2 outside its region.
  const double Ha = 0.01, Hb = 0.1, s = 0.25;
  const double r = max_cross_radius(Ha, Hb, s);
  EXPECT_DOUBLE_EQ(r + 0.5 * s * Hb + 0.5 * s * Ha, Hb * (1 + s));
  EXPECT_LT(r, Hb * (1 + s));
  EXPECT_GT(r, Hb);  // a radius up to B's support is always safe when H_A <= H_B
}

}  // namespace
}  // namespace tfsph
