// Film normals: weighted PCA, sign continuity, orientation, degenerate neighbourhoods.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/random.hpp"
#include "film/normals.hpp"
#include "film_test_support.hpp"
#include "geometry/analytic_surfaces.hpp"

namespace {

using namespace tfsph;
using namespace tfsph::testing_support;

struct AngleStats {
  double rms = 0, max = 0;
};

AngleStats angle_error(const std::vector<double>& n, const std::vector<double>& exact) {
  AngleStats s;
  const size_t count = n.size() / 3;
  for (size_t i = 0; i < count; ++i) {
    // atan2(|a × b|, a·b) stays accurate for tiny angles, where acos(a·b) bottoms out at 2e-8.
    double c[3];
    vec3::cross(&n[3 * i], &exact[3 * i], c);
    const double angle = std::atan2(vec3::norm(c), vec3::dot(&n[3 * i], &exact[3 * i]));
    s.rms += angle * angle / static_cast<double>(count);
    s.max = std::max(s.max, angle);
  }
  s.rms = std::sqrt(s.rms);
  return s;
}

// The first-step procedure documented in normals.hpp: zero normals, accept every orientation,
// sign by the known side, refit with the real rule.
std::vector<double> bootstrap_normals(const std::vector<double>& x, const NeighborList& list, double H,
                                      const std::vector<double>& side) {
  const size_t n = x.size() / 3;
  std::vector<double> normal(3 * n, 0.0);
  compute_normals(n, x.data(), list, FilmNeighborRule{H, -1.0}, normal.data());
  for (size_t i = 0; i < n; ++i)
    if (vec3::dot(&normal[3 * i], &side[3 * i]) < 0)
      for (int k = 0; k < 3; ++k) normal[3 * i + k] *= -1;
  compute_normals(n, x.data(), list, FilmNeighborRule{H, 0.2}, normal.data());
  return normal;
}

TEST(FilmNormals, PlaneIsExactForRandomPoints) {
  double n_true[3] = {0.3, -0.5, 0.8};
  vec3::normalize(n_true);
  double e1[3], e2[3];
  tangent_basis(n_true, e1, e2);
  const CounterRandom rng(5);
  const size_t n = 1500;
  std::vector<double> x(3 * n);
  for (size_t i = 0; i < n; ++i) {
    const double a = rng.uniform(i, 0, RandomStream::kTest, 0), b = rng.uniform(i, 0, RandomStream::kTest, 1);
    for (int k = 0; k < 3; ++k) x[3 * i + k] = 10.0 + a * e1[k] + b * e2[k] + 0.25 * n_true[k];
  }
  const double H = 4 * std::sqrt(1.0 / n);
  const NeighborList list = all_owned_list(x, H);
  const std::vector<double> side(3 * n, 0.0);
  std::vector<double> exact;
  for (size_t i = 0; i < n; ++i) exact.insert(exact.end(), n_true, n_true + 3);
  std::vector<double> normal = bootstrap_normals(x, list, H, exact);
  // Every particle, edges included: the points are coplanar, so only round-off remains
  // (coordinates ~10 m carry 2e-15 m errors against offsets ~H = 0.1 m: ~1e-13 rad).
  EXPECT_LT(angle_error(normal, exact).max, 1e-12);
}

TEST(FilmNormals, SphereErrorShrinksWithSpacing) {
  // Kernel radius 4 (H = 4 sqrt(4π/n)). Measured RMS / max angle [rad]:
  //   even (Fibonacci) n = 1000: 2.9e-3 / 7.6e-3;  4000: 1.15e-3 / 3.6e-3;  16000: 4.6e-4 / 1.8e-3
  //   random           n = 1000: 2.5e-2 / 7.6e-2;  4000: 1.24e-2 / 4.8e-2;  16000: 6.1e-3 / 2.1e-2
  // Random sampling converges like H/R ∝ n^-1/2 (the PCA tilt is sampling noise of relative size
  // 1/√(neighbours) times the patch's slope H/R): ratio 2 per 4× points. The Fibonacci spiral's
  // neighbourhoods are nearly but not exactly symmetric; its error falls by 2.5 per 4× points
  // (like H^1.3) and is 10× below random. Bounds are 1.5× the measurements; the ratios are checked
  // to ±0.4.
  const double centre[3] = {0, 0, 0};
  const struct {
    size_t n;
    double even_rms, even_max, random_rms, random_max;
  } cases[] = {{1000, 2.9e-3, 7.6e-3, 2.5e-2, 7.6e-2}, {4000, 1.15e-3, 3.6e-3, 1.24e-2, 4.8e-2},
               {16000, 4.6e-4, 1.8e-3, 6.1e-3, 2.1e-2}};
  double previous_even = 0, previous_random = 0;
  for (const auto& c : cases) {
    for (bool even : {true, false}) {
      const SurfacePoints s = even ? sample_sphere_even(c.n, 1.0, centre) : sample_sphere_random(c.n, 1.0, centre, 3);
      const double H = 4 * s.mean_spacing();
      const NeighborList list = all_owned_list(s.position, H);
      const std::vector<double> normal = bootstrap_normals(s.position, list, H, s.normal);
      const AngleStats e = angle_error(normal, s.normal);
      EXPECT_LT(e.rms, 1.5 * (even ? c.even_rms : c.random_rms)) << "n=" << c.n << " even=" << even;
      EXPECT_LT(e.max, 1.5 * (even ? c.even_max : c.random_max)) << "n=" << c.n << " even=" << even;
      double& previous = even ? previous_even : previous_random;
      if (previous > 0) {
        const double ratio = previous / e.rms;
        EXPECT_NEAR(ratio, even ? 2.5 : 2.0, 0.4) << "convergence order, n=" << c.n;
      }
      previous = e.rms;
    }
  }
}

TEST(FilmNormals, SignStaysContinuousWhileThePlaneTurnsOver) {
  // A lattice patch turning about the x axis by 10° per step through a full turn: each step's PCA
  // normal must continue the previous one, so after 180° it points opposite to where it started
  // (a sign rule by, say, a fixed axis would flip it back).
  const double origin[3] = {0.3, 0.2, -0.1};
  const double dx = 0.05, H = 4 * dx;
  double n0[3] = {0, 0, 1};
  std::vector<double> normal;
  const size_t count = plane_lattice(8, dx, false, origin, n0).size() / 3;
  for (size_t i = 0; i < count; ++i) normal.insert(normal.end(), {0.0, 0.0, 1.0});
  for (int step = 1; step <= 36; ++step) {
    const double angle = step * std::numbers::pi / 18;
    const double n_turned[3] = {0, -std::sin(angle), std::cos(angle)};
    const std::vector<double> x = plane_lattice(8, dx, false, origin, n_turned);
    const NeighborList list = all_owned_list(x, H);
    const std::vector<double> previous = normal;
    compute_normals(count, x.data(), list, FilmNeighborRule{H, 0.2}, normal.data());
    for (size_t i = 0; i < count; ++i) {
      EXPECT_GT(vec3::dot(&normal[3 * i], &previous[3 * i]), 0.98);  // cos 10° = 0.985
      EXPECT_NEAR(vec3::dot(&normal[3 * i], n_turned), 1.0, 1e-12) << "step " << step;
    }
  }
}

TEST(FilmNormals, SignFollowsPreviousNormalNotTheEigenSolver) {
  // Previous normals point down (−z); the sheet tilts by 3°. The new normals must point down too.
  const double origin[3] = {0, 0, 0};
  const double tilt = 3 * std::numbers::pi / 180;
  const double n_tilted[3] = {std::sin(tilt), 0, std::cos(tilt)};
  const std::vector<double> x = plane_lattice(6, 0.1, true, origin, n_tilted);
  const size_t count = x.size() / 3;
  std::vector<double> normal;
  for (size_t i = 0; i < count; ++i) normal.insert(normal.end(), {0.0, 0.0, -1.0});
  const NeighborList list = all_owned_list(x, 0.4);
  EXPECT_EQ(compute_normals(count, x.data(), list, FilmNeighborRule{0.4, 0.2}, normal.data()), 0u);
  for (size_t i = 0; i < count; ++i) EXPECT_NEAR(vec3::dot(&normal[3 * i], n_tilted), -1.0, 1e-12);
}

TEST(FilmNormals, OrientOutwardAndAlong) {
  const double centre[3] = {1, 2, 3};
  SurfacePoints s = sample_sphere_random(500, 0.5, centre, 8);
  std::vector<double> normal = s.normal;
  for (size_t i = 0; i < s.size(); i += 3)
    for (int k = 0; k < 3; ++k) normal[3 * i + k] *= -1;
  orient_outward(s.size(), s.position.data(), centre, normal.data());
  EXPECT_EQ(normal, s.normal);
  const double down[3] = {0, 0, -1};
  orient_along(s.size(), down, normal.data());
  for (size_t i = 0; i < s.size(); ++i) EXPECT_LE(normal[3 * i + 2], 0.0);
}

TEST(FilmNormals, DegenerateNeighbourhoodsKeepThePreviousNormal) {
  // Particle 0 alone; particles 1-5 on a line (no plane); particles 6.. a proper patch.
  std::vector<double> x = {5, 5, 5};
  for (int k = 0; k < 5; ++k) x.insert(x.end(), {0.01 * k, 0.0, 0.0});
  const double origin[3] = {-3, 0, 0}, up[3] = {0, 0, 1};
  const std::vector<double> patch = plane_lattice(3, 0.01, false, origin, up);
  x.insert(x.end(), patch.begin(), patch.end());
  const size_t count = x.size() / 3;
  const double previous[3] = {0.6, 0.0, 0.8};
  std::vector<double> normal;
  for (size_t i = 0; i < count; ++i) normal.insert(normal.end(), previous, previous + 3);
  const NeighborList list = all_owned_list(x, 0.05);
  EXPECT_EQ(compute_normals(count, x.data(), list, FilmNeighborRule{0.05, -1.0}, normal.data()), 6u);
  for (size_t i = 0; i < 6; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(normal[3 * i + k], previous[k]);
  for (size_t i = 6; i < count; ++i) EXPECT_NEAR(normal[3 * i + 2], 1.0, 1e-12);
}

TEST(FilmNeighborRule, DistanceAndOrientation) {
  const FilmNeighborRule rule{1.0, 0.2};
  const double a[3] = {0, 0, 0}, b[3] = {0.99, 0, 0}, far[3] = {1.0, 0, 0};
  const double up[3] = {0, 0, 1}, tilted[3] = {0.97, 0, 0.2431049}, down[3] = {0, 0, -1};
  EXPECT_TRUE(is_film_neighbor(rule, a, up, b, up));
  EXPECT_FALSE(is_film_neighbor(rule, a, up, far, up));  // strictly inside H
  EXPECT_TRUE(is_film_neighbor(rule, a, up, b, tilted));  // n·n = 0.2431 >= 0.2
  EXPECT_FALSE(is_film_neighbor(rule, a, up, b, down));
  EXPECT_TRUE(is_film_neighbor(FilmNeighborRule{1.0, -1.0}, a, up, b, down));
}

}  // namespace
