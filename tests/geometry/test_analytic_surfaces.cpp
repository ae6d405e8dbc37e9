// Samplings of the analytic test surfaces: points on the surface, exact normals and curvatures,
// uniform by area, deterministic; the even sphere's spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "core/error.hpp"
#include "geometry/analytic_surfaces.hpp"
#include "geometry/vec3.hpp"
#include "neighbors/cell_list.hpp"

namespace {

using namespace tfsph;
constexpr double kPi = std::numbers::pi;

// A binomial fraction of n draws with probability p lies within 5σ except with odds ~1e-6.
void expect_fraction(double observed, double p, size_t n, const char* what) {
  const double sigma = std::sqrt(p * (1 - p) / static_cast<double>(n));
  EXPECT_NEAR(observed, p, 5 * sigma) << what;
}

TEST(AnalyticSurfaces, RandomSphere) {
  const double centre[3] = {0.5, -1.0, 2.0};
  const SurfacePoints s = sample_sphere_random(20000, 0.7, centre, 11);
  ASSERT_EQ(s.size(), 20000u);
  EXPECT_DOUBLE_EQ(s.area, 4 * kPi * 0.49);
  size_t upper = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    double d[3];
    vec3::sub(&s.position[3 * i], centre, d);
    EXPECT_NEAR(vec3::norm(d), 0.7, 1e-15);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.normal[3 * i + k], d[k] / 0.7, 1e-15);
    EXPECT_EQ(s.mean_curvature[i], -1.0 / 0.7);
    EXPECT_TRUE(std::isinf(s.edge_distance[i]));
    upper += d[2] > 0.35;  // the cap above z = R/2 holds a quarter of the area
  }
  expect_fraction(static_cast<double>(upper) / s.size(), 0.25, s.size(), "cap z > R/2");
}

TEST(AnalyticSurfaces, RandomTorus) {
  const double c = kValidationTorusCentreRadius, a = kValidationTorusTubeRadius;
  const SurfacePoints s = sample_random(AnalyticSurface::kTorus, 20000, 5);
  EXPECT_NEAR(s.area, 4 * kPi * kPi * a * c, 1e-14);
  size_t outer = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double* x = &s.position[3 * i];
    const double ring = std::hypot(x[0], x[2]);
    EXPECT_NEAR(std::hypot(ring - c, x[1]), a, 1e-14);
    // Outward normal: from the nearest point of the centre circle to x.
    const double centre[3] = {c * x[0] / ring, 0.0, c * x[2] / ring};
    double d[3];
    vec3::sub(x, centre, d);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.normal[3 * i + k], d[k] / a, 1e-13);
    // κ_c = −(c + 2a cos v) / (2a (c + a cos v)) with cos v = (ring − c)/a.
    const double cos_v = (ring - c) / a;
    EXPECT_NEAR(s.mean_curvature[i], -(c + 2 * a * cos_v) / (2 * a * (c + a * cos_v)), 1e-12);
    outer += ring > c;
  }
  // Area with cos v > 0 over the whole area: (π c + 2a) / (2π c). Uniform in v would give 1/2.
  expect_fraction(static_cast<double>(outer) / s.size(), (kPi * c + 2 * a) / (2 * kPi * c), s.size(), "outer half");
  // Principal curvatures at the outer and inner equators (independent of the formula above).
  EXPECT_NEAR(-(c + 2 * a) / (2 * a * (c + a)), -0.5 * (1 / a + 1 / (c + a)), 1e-15);
  EXPECT_NEAR(-(c - 2 * a) / (2 * a * (c - a)), -0.5 * (1 / a - 1 / (c - a)), 1e-15);
}

double trig_f(double x, double z) { return 0.1 * (3 * std::sin(x) + 2 * std::cos(z) + 4 * std::sin(2 * x + z)); }

TEST(AnalyticSurfaces, RandomTrigonometric) {
  const SurfacePoints s = sample_random(AnalyticSurface::kTrigonometric, 20000, 9);
  size_t left = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double x = s.position[3 * i], y = s.position[3 * i + 1], z = s.position[3 * i + 2];
    ASSERT_TRUE(x >= 0 && x <= 2 * kPi && z >= 0 && z <= 2 * kPi);
    EXPECT_NEAR(y, trig_f(x, z), 1e-15);
    EXPECT_DOUBLE_EQ(s.edge_distance[i], std::min({x, 2 * kPi - x, z, 2 * kPi - z}));
    left += x < kPi;
    if (i % 50) continue;
    // Independent check by finite differences (δ = 1e-4: truncation ~δ² f''' ~ 1e-8, round-off
    // ~1e-16/δ² ~ 1e-8 in the second differences): normal from ∇f, κ_c = −½ ∇·n.
    const double d = 1e-4;
    auto normal_at = [&](double px, double pz, double n[3]) {
      const double fx = (trig_f(px + d, pz) - trig_f(px - d, pz)) / (2 * d);
      const double fz = (trig_f(px, pz + d) - trig_f(px, pz - d)) / (2 * d);
      n[0] = -fx;
      n[1] = 1;
      n[2] = -fz;
      vec3::normalize(n);
    };
    double n[3], nxp[3], nxm[3], nzp[3], nzm[3];
    normal_at(x, z, n);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.normal[3 * i + k], n[k], 1e-7);
    normal_at(x + d, z, nxp);
    normal_at(x - d, z, nxm);
    normal_at(x, z + d, nzp);
    normal_at(x, z - d, nzm);
    const double divergence = (nxp[0] - nxm[0]) / (2 * d) + (nzp[2] - nzm[2]) / (2 * d);
    EXPECT_NEAR(s.mean_curvature[i], -0.5 * divergence, 1e-5);
  }
  // Uniform by area: the fraction with x < π equals that half's share of the area (midpoint
  // rule on 2000² cells, error ~1e-7).
  double half_area = 0;
  const int m = 2000;
  const double hx = kPi / m, hz = 2 * kPi / m;
  for (int ix = 0; ix < m; ++ix)
    for (int iz = 0; iz < m; ++iz) {
      const double x = (ix + 0.5) * hx, z = (iz + 0.5) * hz;
      const double fx = 0.1 * (3 * std::cos(x) + 8 * std::cos(2 * x + z)), fz = 0.1 * (-2 * std::sin(z) + 4 * std::cos(2 * x + z));
      half_area += std::sqrt(1 + fx * fx + fz * fz) * hx * hz;
    }
  expect_fraction(static_cast<double>(left) / s.size(), half_area / s.area, s.size(), "x < π");
}

TEST(AnalyticSurfaces, TrigonometricAreaConverged) {
  const double area = trigonometric_surface_area();
  // Between the flat square and the square times the largest area element sqrt(2.57).
  EXPECT_GT(area, 4 * kPi * kPi);
  EXPECT_LT(area, 4 * kPi * kPi * std::sqrt(2.57));
  // The periodic trapezoidal rule converges geometrically: 160² nodes already agree to 1e-12.
  const int m = 160;
  const double step = 2 * kPi / m;
  double coarse = 0;
  for (int ix = 0; ix < m; ++ix)
    for (int iz = 0; iz < m; ++iz) {
      const double x = ix * step, z = iz * step;
      const double fx = 0.1 * (3 * std::cos(x) + 8 * std::cos(2 * x + z)), fz = 0.1 * (-2 * std::sin(z) + 4 * std::cos(2 * x + z));
      coarse += std::sqrt(1 + fx * fx + fz * fz) * step * step;
    }
  EXPECT_NEAR(coarse, area, 1e-12 * area);
}

TEST(AnalyticSurfaces, Deterministic) {
  for (AnalyticSurface surface : {AnalyticSurface::kSphere, AnalyticSurface::kTorus, AnalyticSurface::kTrigonometric}) {
    const SurfacePoints a = sample_random(surface, 500, 42), b = sample_random(surface, 500, 42);
    const SurfacePoints c = sample_random(surface, 500, 43);
    EXPECT_EQ(a.position, b.position);
    EXPECT_NE(a.position, c.position);
    // A point depends on its index only, not on how many are drawn.
    const SurfacePoints longer = sample_random(surface, 700, 42);
    EXPECT_TRUE(std::equal(a.position.begin(), a.position.end(), longer.position.begin()));
  }
}

TEST(AnalyticSurfaces, EvenSphereSpacing) {
  const double centre[3] = {0, 0, 1};
  const size_t n = 4000;
  const SurfacePoints s = sample_sphere_even(n, 2.0, centre);
  ASSERT_EQ(s.size(), n);
  const double spacing = s.mean_spacing();
  EXPECT_DOUBLE_EQ(spacing, std::sqrt(4 * kPi * 4.0 / n));
  std::vector<std::uint64_t> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  const NeighborList list = build_neighbor_list(s.position, n, ids, 2 * spacing);
  double nn_min = 1e300, nn_max = 0, nn_sum = 0;
  for (size_t i = 0; i < n; ++i) {
    double d[3];
    vec3::sub(&s.position[3 * i], centre, d);
    EXPECT_NEAR(vec3::norm(d), 2.0, 1e-14);
    double nearest = 1e300;
    for (std::uint32_t j : list.of(i)) {
      double e[3];
      vec3::sub(&s.position[3 * j], &s.position[3 * i], e);
      nearest = std::min(nearest, vec3::norm(e));
    }
    nn_min = std::min(nn_min, nearest);
    nn_max = std::max(nn_max, nearest);
    nn_sum += nearest;
  }
  // Measured for n = 4000: nearest-neighbour distance min 0.872, mean 0.968, max 0.997 (× spacing;
  // 98% of points within 0.94–1.00); a hexagonal lattice of the same density would give 1.07.
  // The bounds leave ±0.03.
  EXPECT_GT(nn_min / spacing, 0.84);
  EXPECT_LT(nn_max / spacing, 1.03);
  EXPECT_NEAR(nn_sum / n / spacing, 0.968, 0.03);
}

TEST(AnalyticSurfaces, BadInput) {
  const double centre[3] = {0, 0, 0};
  EXPECT_THROW(sample_sphere_even(0, 1.0, centre), Error);
  EXPECT_THROW(sample_sphere_even(10, -1.0, centre), Error);
  EXPECT_THROW(sample_sphere_random(10, std::nan(""), centre, 1), Error);
  EXPECT_THROW(sample_torus_random(10, 0.2, 0.3, 1), Error);
  EXPECT_THROW(parse_analytic_surface("cube"), Error);
  EXPECT_EQ(parse_analytic_surface("trig"), AnalyticSurface::kTrigonometric);
  EXPECT_STREQ(analytic_surface_name(AnalyticSurface::kTorus), "torus");
}

}  // namespace
