// The transition rules as plain functions: film → bulk criteria (neighbours, curvature, thickness), the nearest merge target with
// ties to the lower id and the approach test, the puncture, and exactness of 2m <-> m_b/2.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "config/deck.hpp"
#include "core/error.hpp"
#include "transitions/transitions.hpp"

namespace tfsph {
namespace {

// A 5×5 lattice of spacing 1 in z = 0 plus one far-away particle; list = all pairs.
struct Patch {
  std::vector<double> x, n, kappa, boundary;
  NeighborList list;
};
Patch patch() {
  Patch p;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) p.x.insert(p.x.end(), {double(i), double(j), 0.0});
  p.x.insert(p.x.end(), {20.0, 20.0, 0.0});
  const size_t n = p.x.size() / 3;
  for (size_t i = 0; i < n; ++i) p.n.insert(p.n.end(), {0.0, 0.0, 1.0});
  p.kappa.assign(n, 0.1);
  p.boundary.assign(n, 0.0);
  p.list.offset.push_back(0);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j)
      if (j != i) p.list.index.push_back(static_cast<std::uint32_t>(j));
    p.list.offset.push_back(p.list.index.size());
  }
  return p;
}

TEST(TransitionRules, FilmToBulkByNeighboursAndCurvature) {
  Patch p = patch();
  const size_t n = p.kappa.size();
  p.kappa[12] = -50.0;  // a sharp fold of either sign counts: |2κ_c| > κ0
  p.kappa[3] = 50.0;
  p.boundary[3] = 1.0;  // rim particles never leave
  std::vector<char> out;
  mark_film_to_bulk(n, p.x.data(), p.n.data(), p.kappa.data(), p.boundary.data(), p.list, {1.5, 0.2}, 10.0, 2, out);
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], (i == 12 || i == 25) ? 1 : 0) << i;
  // κ0 = 0 switches the curvature criterion off; the lone particle still goes.
  mark_film_to_bulk(n, p.x.data(), p.n.data(), p.kappa.data(), p.boundary.data(), p.list, {1.5, 0.2}, 0.0, 2, out);
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], i == 25 ? 1 : 0) << i;
  // A flipped normal is not a film neighbour (n_i·n_j < 0.2): corner 0 keeps only particle 5.
  p.n[3 * 1 + 2] = -1.0;
  mark_film_to_bulk(n, p.x.data(), p.n.data(), p.kappa.data(), p.boundary.data(), p.list, {1.1, 0.2}, 0.0, 2, out);
  EXPECT_EQ(out[0], 1);
}

TEST(TransitionRules, FilmToBulkByThickness) {
  // The dripping mode: h > max_half_thickness goes (strictly above; equal stays), rims never,
  // and 0 switches the criterion off.
  Patch p = patch();
  const size_t n = p.kappa.size();
  std::vector<double> h(n, 1e-6);
  h[7] = 2.6e-6;
  h[8] = 2.5e-6;
  h[3] = 9e-6;
  p.boundary[3] = 1.0;
  std::vector<char> out;
  mark_film_to_bulk(n, p.x.data(), p.n.data(), p.kappa.data(), p.boundary.data(), p.list, {1.5, 0.2}, 0.0, 2, out,
                    h.data(), 2.5e-6);
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], (i == 7 || i == 25) ? 1 : 0) << i;
  mark_film_to_bulk(n, p.x.data(), p.n.data(), p.kappa.data(), p.boundary.data(), p.list, {1.5, 0.2}, 0.0, 2, out,
                    h.data(), 0.0);
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], i == 25 ? 1 : 0) << i;
}

TEST(TransitionRules, RelativeThicknessLimitIsRTimesTheMeanAndNeedsRAboveOne) {
  // The limit r·h̄ (h̄ = Σh / count over the free particles), +inf when off or the film is empty.
  EXPECT_DOUBLE_EQ(relative_thickness_limit(1.25, 4.0e-6, 4.0), 1.25e-6);
  EXPECT_TRUE(std::isinf(relative_thickness_limit(0.0, 4.0e-6, 4.0)));
  EXPECT_TRUE(std::isinf(relative_thickness_limit(1.25, 0.0, 0.0)));
  // With it, a uniform film (h = h̄) keeps every particle and one 30% above the mean leaves.
  Patch p = patch();
  const size_t n = p.kappa.size();
  std::vector<double> h(n, 1e-6);
  h[7] = 1.3e-6;
  double total = 0.0;
  for (double v : h) total += v;
  std::vector<char> out;
  mark_film_to_bulk(n, p.x.data(), p.n.data(), p.kappa.data(), p.boundary.data(), p.list, {1.5, 0.2}, 0.0, 2, out,
                    h.data(), relative_thickness_limit(1.25, total, double(n)));
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(out[i], (i == 7 || i == 25) ? 1 : 0) << i;
  // The deck rule: r = 0 (off) or r > 1; 0 < r <= 1 would take the average particle, then the
  // next: an error naming the key and its place in the deck.
  const std::string head = "schema_version: 1\nrun: {end_time: 1}\nscene: {type: disk_film}\ntransitions:\n";
  for (const char* ok : {"0", "1.1", "2"})
    EXPECT_NO_THROW(transition_params_from_deck(Deck::from_text(head + "  max_thickness_ratio: " + ok + "\n", "t.yaml"))) << ok;
  for (const char* bad : {"0.5", "1", "1.0"}) {
    try {
      transition_params_from_deck(Deck::from_text(head + "  max_thickness_ratio: " + bad + "\n", "t.yaml"));
      ADD_FAILURE() << "accepted max_thickness_ratio " << bad;
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("t.yaml:5"), std::string::npos) << m;
      EXPECT_NE(m.find("transitions.max_thickness_ratio"), std::string::npos) << m;
    }
  }
}

TEST(TransitionRules, MergeTakesTheNearestWithTiesToTheLowerId) {
  // Film particles (local index = position in the list): ids 9, 4, 7 at x = -1, +1, +0.5.
  std::vector<double> xf = {-1, 0, 0, 1, 0, 0, 0.5, 0, 0};
  std::vector<double> nf = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  std::vector<double> uf(9, 0.0);
  std::vector<std::uint64_t> ids = {9, 4, 7};
  // Bulk particle 0 at the origin, slightly above, moving down; bulk 1 moving up (away).
  std::vector<double> xb = {0, 0, 0.1, 0, 0, 0.1}, ub = {0, 0, -1, 0, 0, 1};
  NeighborList cross;
  // Ascending film id: 4 (index 1), 7 (index 2), 9 (index 0).
  cross.offset = {0, 3, 6};
  cross.index = {1, 2, 0, 1, 2, 0};
  std::vector<long> target;
  find_merge_targets(2, xb.data(), ub.data(), xf.data(), nf.data(), uf.data(), ids.data(), cross, 3.0, 0.2, target);
  EXPECT_EQ(target[0], 2);  // the nearest (x = 0.5), not the first in the list (x = +1)
  EXPECT_EQ(target[1], -1); // moving away from the film
  // Equal distances: ids 9 (x = -1) and 4 (x = +1) -> the lower id, 4.
  xf[6] = 5.0;
  find_merge_targets(2, xb.data(), ub.data(), xf.data(), nf.data(), uf.data(), ids.data(), cross, 3.0, 0.2, target);
  EXPECT_EQ(target[0], 1);
  // Too far off the plane.
  xb[2] = 0.3;
  find_merge_targets(2, xb.data(), ub.data(), xf.data(), nf.data(), uf.data(), ids.data(), cross, 3.0, 0.2, target);
  EXPECT_EQ(target[0], -1);
}

TEST(TransitionRules, PunctureTakesTheRegionAndPushesInward) {
  std::vector<double> x = {0, 0, 1, 0.15, 0, 1, 0.5, 0, 1}, n = {0, 0, 1, 0, 0, 1, 0, 0, 1}, u(9, 0.0), b(3, 0.0);
  Puncture p;
  p.center = {0, 0, 1};
  p.radius = 0.1;
  p.speed = 2.0;
  std::vector<char> out;
  puncture_film(3, x.data(), n.data(), b.data(), p, u.data(), out);
  EXPECT_EQ(out, (std::vector<char>{1, 0, 0}));
  EXPECT_DOUBLE_EQ(u[2], -2.0);
  EXPECT_DOUBLE_EQ(u[5], -2.0 * (1 - 0.15 / 0.2));
  EXPECT_EQ(u[8], 0.0);
}

TEST(TransitionRules, HalfAndWholeMassesAreExact) {
  // Multiplying or dividing by 2 only changes the exponent: exact for every normal double.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> e(-300.0, 300.0);
  for (int k = 0; k < 100000; ++k) {
    const double m = std::pow(10.0, e(rng)) * (1.0 + 1e-3 * k);
    EXPECT_EQ((2.0 * m) * 0.5, m);
    EXPECT_EQ(2.0 * (0.5 * m), m);
  }
}

}  // namespace
}  // namespace tfsph
