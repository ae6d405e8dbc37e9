// The transition rules as plain functions: film → bulk criteria (neighbours, curvature, thickness, edge erosion), the nearest merge target with
// ties to the lower id and the approach test, the puncture, and exactness of 2m <-> m_b/2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "config/deck.hpp"
#include "core/random.hpp"
#include "film/edge_tension.hpp"
#include "neighbors/cell_list.hpp"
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
  std::vector<std::uint32_t> offset{0}, index;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j)
      if (j != i) index.push_back(static_cast<std::uint32_t>(j));
    offset.push_back(static_cast<std::uint32_t>(index.size()));
  }
  p.list = NeighborList::from_csr(offset, index);
  return p;
}

// The head of a transitions deck; the body that follows it starts on line 5.
const std::string kTransitionsDeckHead =
    "schema_version: 1\nrun: {end_time: 1}\nscene: {type: disk_film}\ntransitions:\n";

// The transitions deck kTransitionsDeckHead + body is read without error.
void expect_deck_accepted(const std::string& body) {
  EXPECT_NO_THROW(transition_params_from_deck(Deck::from_text(kTransitionsDeckHead + body, "t.yaml"))) << body;
}

// The transitions deck kTransitionsDeckHead + body is refused with an error that contains each
// of `words` (the place "t.yaml:LINE" and the keys it names).
void expect_deck_error(const std::string& body, std::initializer_list<std::string> words) {
  try {
    transition_params_from_deck(Deck::from_text(kTransitionsDeckHead + body, "t.yaml"));
    ADD_FAILURE() << "accepted\n" << body;
  } catch (const Error& e) {
    const std::string m = e.what();
    for (const std::string& w : words) EXPECT_NE(m.find(w), std::string::npos) << w << " not in: " << m;
  }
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
  for (const char* ok : {"0", "1.1", "2"}) expect_deck_accepted(std::string("  max_thickness_ratio: ") + ok + "\n");
  for (const char* bad : {"0.5", "1", "1.0"})
    expect_deck_error(std::string("  max_thickness_ratio: ") + bad + "\n", {"t.yaml:5", "transitions.max_thickness_ratio"});
}

TEST(TransitionRules, EdgeErosionNeedsFilmToBulk) {
  // The erosion sends film particles to the bulk: with film_to_bulk off it would silently do
  // nothing, so that is an error naming the key and its line; v_e = 0 with it off is fine.
  expect_deck_accepted("  film_to_bulk: true\n  edge_erosion_speed: 1.0\n");
  expect_deck_accepted("  film_to_bulk: false\n  edge_erosion_speed: 0\n");
  expect_deck_error("  film_to_bulk: false\n  edge_erosion_speed: 1.0\n",
                    {"t.yaml:6", "transitions.edge_erosion_speed", "film_to_bulk"});
}

TEST(TransitionRules, MergeTakesTheNearestWithTiesToTheLowerId) {
  // Film particles (local index = position in the list): ids 9, 4, 7 at x = -1, +1, +0.5.
  std::vector<double> xf = {-1, 0, 0, 1, 0, 0, 0.5, 0, 0};
  std::vector<double> nf = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  std::vector<double> uf(9, 0.0);
  std::vector<std::uint64_t> ids = {9, 4, 7};
  // Bulk particle 0 at the origin, slightly above, moving down; bulk 1 moving up (away).
  std::vector<double> xb = {0, 0, 0.1, 0, 0, 0.1}, ub = {0, 0, -1, 0, 0, 1};
  // Ascending film id: 4 (index 1), 7 (index 2), 9 (index 0).
  const NeighborList cross = NeighborList::from_csr(std::vector<std::uint32_t>{0, 3, 6},
                                                    std::vector<std::uint32_t>{1, 2, 0, 1, 2, 0});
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

// A flat square lattice (spacing dx) with free edges, or a closed sphere (Fibonacci points, even
// spacing), with offsets e_i of the edge detector of film/edge_tension.hpp at H = 4 spacings.
struct Sheet {
  std::vector<double> x, n, V, h, b, e;
  std::vector<std::uint64_t> ids;
};
Sheet finish(Sheet s, double H) {
  const size_t N = s.V.size();
  const NeighborList nl = build_neighbor_list(s.x, N, s.ids, H);
  s.e.assign(N, 0.0);
  edge_offset(N, s.x.data(), s.n.data(), s.V.data(), s.h.data(), nl, FilmNeighborRule{H, 0.2}, s.e.data());
  return s;
}
Sheet lattice(int nx, int ny, double dx, double h0) {
  Sheet s;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      s.x.insert(s.x.end(), {i * dx, j * dx, 0.0});
      s.n.insert(s.n.end(), {0.0, 0.0, 1.0});
      s.V.push_back(h0 * dx * dx);
      s.h.push_back(h0);
      s.b.push_back(0.0);
      s.ids.push_back(1000 + s.ids.size());  // not 0..N−1: the draw is keyed by the id, not the index
    }
  return finish(s, 4.0 * dx);
}
Sheet sphere(int N, double R, double h0) {
  Sheet s;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  const double dx = std::sqrt(4.0 * M_PI * R * R / N);
  for (int k = 0; k < N; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / N, r = std::sqrt(1.0 - z * z), phi = golden * k;
    const double u[3] = {r * std::cos(phi), r * std::sin(phi), z};
    s.x.insert(s.x.end(), {R * u[0], R * u[1], R * u[2]});
    s.n.insert(s.n.end(), {u[0], u[1], u[2]});
    s.V.push_back(h0 * dx * dx);
    s.h.push_back(h0);
    s.b.push_back(0.0);
    s.ids.push_back(k);
  }
  return finish(s, 4.0 * dx);
}

TEST(TransitionRules, EdgeErosionTakesTheFreeEdgeAtTheGivenSpeedAndNotAFilmAtRest) {
  const double dx = 0.028, h0 = 250e-9, t_edge = 0.5, e_edge = straight_edge_offset(4.0);
  const CounterRandom random(2021);
  // (1) The weight is the edge tension's: 1 at the calibrated straight-edge offset, 0 at or
  // below t·e_edge, linear between.
  EXPECT_EQ(edge_weight(e_edge, e_edge, t_edge), 1.0);
  EXPECT_EQ(edge_weight(0.5 * e_edge, e_edge, t_edge), 0.0);
  EXPECT_DOUBLE_EQ(edge_weight(0.75 * e_edge, e_edge, t_edge), 0.5);
  // (2) A closed bubble at rest has no edge: every offset is below t·e_edge, so w = 0 and, by
  // the rule, no particle can leave at any rate or step; one step at a rate that would take an
  // edge row (w = 1) in 5 steps (v_e dt/ℓ = 0.2, p = 0.18) confirms it.
  const Sheet ball = sphere(4000, 0.5, h0);
  double e_max = 0.0;
  for (double e : ball.e) e_max = std::max(e_max, e);
  EXPECT_LT(e_max, t_edge * e_edge) << "the sphere's largest offset must be below the edge threshold";
  {
    const double ell = std::sqrt(ball.V[0] / ball.h[0]);
    std::vector<char> out(ball.V.size(), 0);
    mark_edge_erosion(ball.V.size(), ball.ids.data(), ball.e.data(), ball.V.data(), ball.h.data(), ball.b.data(), e_edge,
                      t_edge, 0.2, 0.2 * ell / 0.2, 0, random, out);
    EXPECT_EQ(std::count(out.begin(), out.end(), 1), 0);
  }
  // (3) A flat sheet with free edges: only the outer row (w = 1 on a straight edge; the second
  // row's offset is 0.024/0.118 = 0.2 e_edge < t) ever leaves, and it leaves at the rate v_e/ℓ.
  const int nx = 40, ny = 20;
  const Sheet sheet = lattice(nx, ny, dx, h0);
  const size_t N = sheet.V.size();
  std::vector<double> rim = sheet.b;
  rim[static_cast<size_t>(0 * nx + 20)] = 1.0;  // a rim-pinned particle on the edge never leaves
  const double v = 0.2, dts = 0.05 * dx / v;  // p = 1 − e^−0.05 = 0.0488 per step for w = 1
  std::vector<long> left(N, 0);
  const int steps = 400;
  for (int step = 0; step < steps; ++step) {
    std::vector<char> out(N, 0);
    mark_edge_erosion(N, sheet.ids.data(), sheet.e.data(), sheet.V.data(), sheet.h.data(), rim.data(), e_edge, t_edge, v,
                      dts, static_cast<std::uint64_t>(step), random, out);
    for (size_t i = 0; i < N; ++i) left[i] += out[i];
  }
  long outer = 0, trials = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const size_t k = static_cast<size_t>(j * nx + i);
      const bool edge_row = (j == 0 || j == ny - 1 || i == 0 || i == nx - 1);
      const bool corner_zone = (i < 4 || i > nx - 5) && (j < 4 || j > ny - 5);
      if (!edge_row && !corner_zone) {
        EXPECT_EQ(left[k], 0) << i << "," << j;  // rows inside: w = 0
      }
      if (rim[k] != 0.0) {
        EXPECT_EQ(left[k], 0);
      }
      // Count the straight parts of the y = 0 and y = ny−1 rows, w = 1 exactly there.
      if ((j == 0 || j == ny - 1) && i >= 5 && i < nx - 5 && rim[k] == 0.0) {
        ASSERT_NEAR(edge_weight(sheet.e[k], e_edge, t_edge), 1.0, 1e-12);
        outer += left[k];
        trials += steps;
      }
    }
  // Binomial: p = 1 − e^−0.05 per trial, 59 particles × 400 steps; 5 standard deviations.
  const double p = -std::expm1(-0.05), mean = p * trials, sd = std::sqrt(trials * p * (1 - p));
  EXPECT_NEAR(static_cast<double>(outer), mean, 5.0 * sd) << trials << " trials";
  // (4) The decision is a function of (id, step) only: reversing the particle order (another rank
  // layout) marks the same ids.
  std::vector<size_t> order(N);
  for (size_t i = 0; i < N; ++i) order[i] = N - 1 - i;
  auto permute = [&](const std::vector<double>& a) {
    std::vector<double> r(N);
    for (size_t i = 0; i < N; ++i) r[i] = a[order[i]];
    return r;
  };
  std::vector<std::uint64_t> ids_r(N);
  for (size_t i = 0; i < N; ++i) ids_r[i] = sheet.ids[order[i]];
  const auto e_r = permute(sheet.e), V_r = permute(sheet.V), h_r = permute(sheet.h), b_r = permute(rim);
  for (std::uint64_t step : {0u, 7u, 123u}) {
    std::vector<char> a(N, 0), r(N, 0);
    mark_edge_erosion(N, sheet.ids.data(), sheet.e.data(), sheet.V.data(), sheet.h.data(), rim.data(), e_edge, t_edge, v,
                      dts, step, random, a);
    mark_edge_erosion(N, ids_r.data(), e_r.data(), V_r.data(), h_r.data(), b_r.data(), e_edge, t_edge, v, dts, step,
                      random, r);
    for (size_t i = 0; i < N; ++i) EXPECT_EQ(r[i], a[order[i]]);
  }
  // (5) Off: v_e = 0 or dt = 0; and it only adds to the marks of other criteria.
  std::vector<char> out(N, 1);
  mark_edge_erosion(N, sheet.ids.data(), sheet.e.data(), sheet.V.data(), sheet.h.data(), rim.data(), e_edge, t_edge, 0.0,
                    dts, 0, random, out);
  EXPECT_EQ(std::count(out.begin(), out.end(), 1), static_cast<long>(N));
  std::fill(out.begin(), out.end(), 0);
  mark_edge_erosion(N, sheet.ids.data(), sheet.e.data(), sheet.V.data(), sheet.h.data(), rim.data(), e_edge, t_edge, v,
                    0.0, 0, random, out);
  EXPECT_EQ(std::count(out.begin(), out.end(), 1), 0);
}

// The probability law on synthetic offsets, one step over many particles: p = 1 − exp(−w λΔt)
// with λ = v_e/ℓ. Sensitivity: N = 20000 draws, so 5σ of the count is 5√((1 − p)/(Np)) of N p:
// 2.7% at p = 0.632, 4.4% at 0.393, 11% at 0.095, 16% at 0.049; the alternatives differ by more: a
// linear law w λΔt gives 1.0 instead of 0.632 at λΔt = 1 (+58%) and 0.5 instead of 0.393 at
// w = 0.5 (+27%); w ignored gives 0.632 instead of 0.393 (+61%) and 0.095 instead of 0.049
// (+95%); w applied outside the exponential, w(1 − e^−λΔt), gives 0.316 instead of 0.393 (−20%).
// (At λΔt = 0.1 exp and linear differ by 5%, below the resolution: those two cases test w only.)
TEST(TransitionRules, EdgeErosionProbabilityIsOneMinusExpOfTheWeightedRate) {
  const double e_edge = straight_edge_offset(4.0), t_edge = 0.5, ell = 0.02, h0 = 250e-9, v = 0.5;
  const size_t N = 20000;
  const CounterRandom random(77);
  std::vector<std::uint64_t> ids(N);
  for (size_t i = 0; i < N; ++i) ids[i] = 5 + 11 * i;
  const std::vector<double> V(N, h0 * ell * ell), h(N, h0), b(N, 0.0);
  ASSERT_DOUBLE_EQ(edge_weight(0.75 * e_edge, e_edge, t_edge), 0.5);
  struct Case {
    double offset, rate, p;  // rate = v_e Δt/ℓ; p expected
  };
  const Case cases[] = {{e_edge, 1.0, 1.0 - std::exp(-1.0)},             // 0.632
                        {0.75 * e_edge, 1.0, 1.0 - std::exp(-0.5)},      // w = 0.5: 0.393
                        {e_edge, 0.1, 1.0 - std::exp(-0.1)},             // 0.095
                        {0.75 * e_edge, 0.1, 1.0 - std::exp(-0.05)}};    // half the rate: 0.049
  std::uint64_t step = 3;
  for (const Case& c : cases) {
    const std::vector<double> e(N, c.offset);
    std::vector<char> out(N, 0);
    mark_edge_erosion(N, ids.data(), e.data(), V.data(), h.data(), b.data(), e_edge, t_edge, v, c.rate * ell / v, step++,
                      random, out);
    const double count = static_cast<double>(std::count(out.begin(), out.end(), 1));
    const double mean = N * c.p, sd = std::sqrt(N * c.p * (1.0 - c.p));
    EXPECT_NEAR(count, mean, 5.0 * sd) << "w " << edge_weight(c.offset, e_edge, t_edge) << ", λΔt " << c.rate;
  }
  EXPECT_NEAR(1.0 - std::exp(-1.0), 0.632, 0.001);
}

// The erosion iterated on a static strip, the offsets recomputed on the remaining particles every
// step (as run_transitions does): the measured speed of a straight front, in units of v_e.
// Strip: nx columns (x) × ny rows (y), spacing dx, square or hexagonal (rows along x, every other
// one shifted by dx/2, row pitch √3/2 dx); the 4 outer columns at each x end are rim-pinned
// (boundary = 1, the film going on along x), so only the two y edges erode. In the central window
// (columns 16 .. nx − 17, 4 supports from the pinned ends) the consumed depth per side is
// removed / (2 × columns) rows; the front speed is the depth between 2 and 12 rows consumed over
// the time it took. `rate` = v_e Δt/ℓ, the per-step exponent for w = 1.
double front_speed(bool hexagonal, std::uint64_t seed, double rate, double speed_factor = 1.0, double jitter = 0.0) {
  std::mt19937_64 jrng(seed);
  std::uniform_real_distribution<double> ju(-1.0, 1.0);
  const int nx = 64, ny = 40;
  const double dx = 0.02, h0 = 250e-9, pitch = hexagonal ? 0.5 * std::sqrt(3.0) * dx : dx;
  const double area = dx * pitch, ell = std::sqrt(area), v = 0.3, dt = rate * ell / v;
  const double H = 4.0 * dx, e_edge = straight_edge_offset(4.0), t_edge = 0.5;
  const CounterRandom random(seed);
  std::vector<double> x, b;
  std::vector<std::uint64_t> ids;
  std::vector<char> window;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      x.insert(x.end(), {(i + (hexagonal && j % 2 ? 0.5 : 0.0)) * dx + jitter * dx * ju(jrng), j * pitch + jitter * dx * ju(jrng), 0.0});
      b.push_back(i < 4 || i >= nx - 4 ? 1.0 : 0.0);
      ids.push_back(7 + 3 * ids.size());
      window.push_back(i >= 16 && i < nx - 16);
    }
  const long columns = nx - 32;
  long in_window = std::count(window.begin(), window.end(), 1);
  const long full = in_window;
  double t2 = -1.0, t12 = -1.0;
  for (std::uint64_t step = 0; t12 < 0.0 && step < 100000; ++step) {
    const size_t N = ids.size();
    const NeighborList nl = build_neighbor_list(x, N, ids, H);
    const std::vector<double> n = [&] {
      std::vector<double> r;
      for (size_t i = 0; i < N; ++i) r.insert(r.end(), {0.0, 0.0, 1.0});
      return r;
    }();
    const std::vector<double> V(N, h0 * area), h(N, h0);
    std::vector<double> e(N, 0.0);
    edge_offset(N, x.data(), n.data(), V.data(), h.data(), nl, FilmNeighborRule{H, 0.2}, e.data());
    std::vector<char> out(N, 0);
    mark_edge_erosion(N, ids.data(), e.data(), V.data(), h.data(), b.data(), e_edge, t_edge, speed_factor * v, dt, step,
                      random, out);
    size_t k = 0;
    for (size_t i = 0; i < N; ++i) {
      if (out[i]) {
        in_window -= window[i];
        continue;
      }
      for (int c = 0; c < 3; ++c) x[3 * k + c] = x[3 * i + c];
      b[k] = b[i], ids[k] = ids[i], window[k] = window[i];
      ++k;
    }
    x.resize(3 * k), b.resize(k), ids.resize(k), window.resize(k);
    const double depth = static_cast<double>(full - in_window) / (2.0 * columns);  // rows per side
    const double t = static_cast<double>(step + 1) * dt;
    if (t2 < 0.0 && depth >= 2.0) t2 = t;
    if (t12 < 0.0 && depth >= 12.0) t12 = t;
  }
  return 10.0 * pitch / (t12 - t2) / v;
}

TEST(TransitionRules, EdgeErosionFrontSpeedOnAStrip) {
  // v_e is a rate scale, not the front speed: once an outer particle leaves, the one behind it
  // gets w > 0 only as its neighbourhood empties, so a straight front lags the rate v_e/ℓ per
  // particle. Measured with this function at v_e Δt/ℓ = 0.05 (the deck's mean step: Δt ≈ 1.3 ms,
  // ℓ ≈ 1.8 cm, v_e = 1 m/s gives 0.07), 6 seeds each: square 0.77–0.85 v_e (mean 0.82),
  // hexagonal 0.83–0.92 (mean 0.88), seed-to-seed σ ≈ 0.03; jittered lattices (±0.1–0.3 Δx)
  // 0.79–0.93; at v_e Δt/ℓ = 0.5 the front drops to 0.65–0.75 (one row per step at most).
  // Band [0.70, 1.00]: ≥ 3σ from either lattice's mean. A rate off by 2× moves the measure to
  // ≈ 1.6 or ≈ 0.43 (checked below), far outside.
  const double lo = 0.70, hi = 1.00;
  for (bool hexagonal : {false, true}) {
    const double v = front_speed(hexagonal, 11, 0.05);
    std::cout << (hexagonal ? "hexagonal" : "square") << " front speed " << v << " v_e\n";
    EXPECT_GT(v, lo) << (hexagonal ? "hexagonal" : "square");
    EXPECT_LT(v, hi) << (hexagonal ? "hexagonal" : "square");
  }
  // Sensitivity: the same strip with the rate doubled or halved (front speed in units of the
  // nominal v_e) leaves the band.
  const double doubled = front_speed(false, 11, 0.05, 2.0), halved = front_speed(false, 11, 0.05, 0.5);
  std::cout << "square, rate 2x: " << doubled << ", rate 1/2: " << halved << " (nominal v_e)\n";
  EXPECT_GT(doubled, hi) << "rate 2×: " << doubled;
  EXPECT_LT(halved, lo) << "rate ½: " << halved;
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


TEST(TransitionRules, PerforationSitesArePoissonInTheFilmArea) {
  // 200,000 particles of area A = V/h = 1e-4 m² each, rate 5000 per m² and s, Δt = 0.01 s: each
  // draws with p = 1 − exp(−5e-3) = 4.9875e-3, so the count of sites is binomial with mean ≈ 997.5
  // and σ ≈ 31.5. The bound is 5σ: the draws are fixed by the seed, so the test is deterministic,
  // and a wrong rate (a factor 2 in A, a missing Δt, the wrong sign of expm1) is off by ≥ 15σ.
  const size_t n = 200000;
  std::vector<std::uint64_t> ids(n);
  std::vector<double> x(3 * n, 0.0), V(n, 1e-4 * 2e-7), h(n, 2e-7), boundary(n, 0.0);
  for (size_t i = 0; i < n; ++i) ids[i] = 1000 + 7 * i;
  boundary[5] = 1.0;  // a rim particle never nucleates
  const CounterRandom random(2021);
  const std::array<double, 3> centre{0.0, 0.0, 0.0};
  std::vector<char> site;
  mark_perforation_sites(n, ids.data(), x.data(), V.data(), h.data(), boundary.data(), 5e3, 0.01, 17, random, centre,
                         -1.0, site);
  const double p = -std::expm1(-5e3 * 1e-4 * 0.01);
  const double mean = static_cast<double>(n - 1) * p, sigma = std::sqrt(mean * (1.0 - p));
  const auto count = static_cast<double>(std::count(site.begin(), site.end(), 1));
  EXPECT_NEAR(count, mean, 5.0 * sigma);
  EXPECT_EQ(site[5], 0);
  // The draw is a function of (seed, id, step): the same particles in another order draw the same.
  std::vector<std::uint64_t> reversed(ids.rbegin(), ids.rend());
  std::vector<char> site_reversed;
  mark_perforation_sites(n, reversed.data(), x.data(), V.data(), h.data(), std::vector<double>(n, 0.0).data(), 5e3,
                         0.01, 17, random, centre, -1.0, site_reversed);
  for (size_t i = 0; i < n; ++i)
    if (i != 5) {
      ASSERT_EQ(site[i], site_reversed[n - 1 - i]) << i;
    }
  // Another step draws other sites; rate 0 or dt 0 none.
  std::vector<char> other;
  mark_perforation_sites(n, ids.data(), x.data(), V.data(), h.data(), boundary.data(), 5e3, 0.01, 18, random, centre, -1.0,
                         other);
  EXPECT_NE(site, other);
  mark_perforation_sites(n, ids.data(), x.data(), V.data(), h.data(), boundary.data(), 0.0, 0.01, 17, random, centre, -1.0,
                         other);
  EXPECT_EQ(std::count(other.begin(), other.end(), 1), 0);
  mark_perforation_sites(n, ids.data(), x.data(), V.data(), h.data(), boundary.data(), 5e3, 0.0, 17, random, centre, -1.0,
                         other);
  EXPECT_EQ(std::count(other.begin(), other.end(), 1), 0);
}

TEST(TransitionRules, PerforationFrontAndHoles) {
  // A line of particles along x at 1 cm spacing, every one drawing (rate huge): with a front
  // radius of 0.105 m about x = 0 only the 11 within it (x = 0 … 0.10) are sites.
  const size_t n = 50;
  std::vector<std::uint64_t> ids(n);
  std::vector<double> x(3 * n, 0.0), V(n, 1e-4), h(n, 1.0), boundary(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    ids[i] = i;
    x[3 * i] = 0.01 * static_cast<double>(i);
  }
  std::vector<char> site;
  mark_perforation_sites(n, ids.data(), x.data(), V.data(), h.data(), boundary.data(), 1e12, 1.0, 3, CounterRandom(1),
                         {0.0, 0.0, 0.0}, 0.105, site);
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(site[i], i <= 10 ? 1 : 0) << i;
  // Holes of radius 0.025 m at x = 0.2 and 0.4: particles 18–22 and 38–42 (strictly inside), but
  // not the rim particle 40; a particle already leaving stays marked.
  boundary[40] = 1.0;
  std::vector<char> out(n, 0);
  out[0] = 1;
  mark_within_sites(n, x.data(), boundary.data(), {0.2, 0.0, 0.0, 0.4, 0.0, 0.0}, 0.025, out);
  for (size_t i = 0; i < n; ++i) {
    const bool in = (i >= 18 && i <= 22) || (i >= 38 && i <= 42 && i != 40) || i == 0;
    EXPECT_EQ(out[i], in ? 1 : 0) << i;
  }
}

TEST(TransitionRules, PerforationNeedsARadiusAndFilmToBulk) {
  expect_deck_accepted("  perforation: {rate: 10, radius: 0.05, time: 0.1}\n");
  expect_deck_accepted("  film_to_bulk: false\n  perforation: {rate: 0, radius: 0}\n");
  // Each bad deck and the line its error must name (the radius's when given, else the rate's).
  expect_deck_error("  perforation:\n    rate: 10\n    radius: 0\n", {"t.yaml:7", "transitions.perforation.radius"});
  expect_deck_error("  perforation:\n    rate: 10\n", {"t.yaml:6", "transitions.perforation.radius"});
  expect_deck_error("  film_to_bulk: false\n  perforation:\n    rate: 10\n    radius: 0.05\n", {"t.yaml:7", "film_to_bulk"});
  expect_deck_error("  perforation:\n    rate: 10\n    radius: 0.05\n    front_speed: 1\n",
                    {"t.yaml:8", "transitions.puncture.time"});
  expect_deck_accepted("  puncture: {time: 0.05, center: [0.5, 0, 0], radius: 0.05}\n"
                       "  perforation: {rate: 10, radius: 0.05, front_speed: 1}\n");
}

}  // namespace
}  // namespace tfsph
