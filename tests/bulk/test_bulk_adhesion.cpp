// Unit tests of the bulk particles' adhesion to implicit solids (Akinci et al. 2013 eqs. 6–7 in the
// continuum limit of a surface sample layer with V_k = 1/Σ_l W_kl, bulk/bulk_adhesion.hpp): the
// tables against Akinci's discrete sum over sampled surface points at two sampling densities.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <numbers>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bulk/bulk_adhesion.hpp"
#include "bulk/bulk_kernels.hpp"
#include "bulk/bulk_params.hpp"
#include "config/deck.hpp"
#include "core/error.hpp"

namespace tfsph {
namespace {

constexpr double kH = 0.01;  // support [m]

// Akinci's own sum over boundary samples (eq. 6 with β_A m_i = 1, ρ0 = 1): Ψ_k = V_k =
// 1/Σ_l W(x_k − x_l) over all the samples l (Akinci et al. 2012, W the bulk's cubic spline), brute
// force; returns the force's component along −dir (towards the solid: the positive g). The
// samples must cover 2H about x, so that every sample within H of x has all its neighbours.
double akinci_sample_sum(const double* x, const double* dir, const std::vector<std::array<double, 3>>& samples, double H) {
  double sum = 0.0;
  for (const auto& k : samples) {
    const double e[3] = {x[0] - k[0], x[1] - k[1], x[2] - k[2]};
    const double r = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    const double A = bulk::akinci_adhesion_kernel(r, H);
    if (A == 0.0) continue;
    double w = 0.0;
    for (const auto& l : samples)
      w += bulk::cubic_spline3d(std::sqrt((k[0] - l[0]) * (k[0] - l[0]) + (k[1] - l[1]) * (k[1] - l[1]) + (k[2] - l[2]) * (k[2] - l[2])), H);
    sum += A * (e[0] * dir[0] + e[1] * dir[1] + e[2] * dir[2]) / r / w;
  }
  return sum;
}

// Samples of spacing d on the plane z = 0 within `reach` of (cx, cy) (a square grid through the origin).
std::vector<std::array<double, 3>> plane_samples(double d, double cx, double cy, double reach) {
  std::vector<std::array<double, 3>> out;
  const int n = static_cast<int>(std::ceil(reach / d)) + 1;
  const int i0 = static_cast<int>(std::round(cx / d)), j0 = static_cast<int>(std::round(cy / d));
  for (int i = i0 - n; i <= i0 + n; ++i)
    for (int j = j0 - n; j <= j0 + n; ++j) {
      const double u = i * d, v = j * d;
      if ((u - cx) * (u - cx) + (v - cy) * (v - cy) <= reach * reach) out.push_back({u, v, 0.0});
    }
  return out;
}

// Samples of spacing about d on the surface of a ring (centre line radius R in z = 0, wire radius
// a; a = 0: on the centre line) within `reach` of the point (R, 0, 0) along the ring.
std::vector<std::array<double, 3>> ring_samples(double R, double a, double d, double reach) {
  std::vector<std::array<double, 3>> out;
  const int n_around = a > 0.0 ? std::max(3, static_cast<int>(std::lround(2.0 * std::numbers::pi * a / d))) : 1;
  const int n_along = static_cast<int>(std::ceil(reach / d));
  for (int j = -n_along; j <= n_along; ++j) {
    const double angle = j * d / R;
    for (int k = 0; k < n_around; ++k) {
      const double theta = 2.0 * std::numbers::pi * k / n_around;
      const double rho = R + a * std::cos(theta);
      out.push_back({rho * std::cos(angle), rho * std::sin(angle), a * std::sin(theta)});
    }
  }
  return out;
}

ImplicitSolid floor_plane() {
  ImplicitSolid s;
  s.type = SolidType::kPlane;
  s.name = "floor";
  s.center = {0.0, 0.0, 0.0};
  s.axis = {0.0, 0.0, 1.0};
  return s;
}

TEST(BulkAdhesion, KernelHasAkincisSupportAndScaling) {
  // Zero up to H/2 and beyond H (eq. 7), positive in between.
  EXPECT_EQ(bulk::akinci_adhesion_kernel(0.0, kH), 0.0);
  EXPECT_EQ(bulk::akinci_adhesion_kernel(0.5 * kH, kH), 0.0);
  EXPECT_EQ(bulk::akinci_adhesion_kernel(1.01 * kH, kH), 0.0);
  for (double s : {0.51, 0.6, 0.75, 0.9, 0.99}) EXPECT_GT(bulk::akinci_adhesion_kernel(s * kH, kH), 0.0) << s;
  // Peak at r = 3H/4 (d/dr of −4r²/H + 6r − 2H vanishes there), value 0.007/H³ · (1/4)^(1/4).
  EXPECT_NEAR(bulk::akinci_adhesion_kernel(0.75 * kH, kH), 0.007 / (kH * kH * kH) * std::pow(0.25, 0.25),
              1e-12 / (kH * kH * kH));
  EXPECT_GT(bulk::akinci_adhesion_kernel(0.75 * kH, kH), bulk::akinci_adhesion_kernel(0.7 * kH, kH));
  EXPECT_GT(bulk::akinci_adhesion_kernel(0.75 * kH, kH), bulk::akinci_adhesion_kernel(0.8 * kH, kH));
  // A is 1/m³: A(λr; λH) = A(r; H)/λ³.
  EXPECT_NEAR(bulk::akinci_adhesion_kernel(0.6 * 2 * kH, 2 * kH), bulk::akinci_adhesion_kernel(0.6 * kH, kH) / 8.0,
              1e-12 * bulk::akinci_adhesion_kernel(0.6 * kH, kH));
}

TEST(BulkAdhesion, PlaneTableIsTheLimitOfAkincisSurfaceSampleSum) {
  const SolidAdhesionTable table(floor_plane(), kH);
  const double up[3] = {0.0, 0.0, 1.0};
  // The normalisation's integrals: ∫_plane W dA = 1.4/H, ∫_line W dt = 6/(π H²) (by quadrature).
  {
    const int cells = 100000;
    double plane = 0.0, line = 0.0;
    for (int c = 0; c < cells; ++c) {
      const double s = (c + 0.5) * kH / cells;
      plane += 2.0 * std::numbers::pi * s * bulk::cubic_spline3d(s, kH) * kH / cells;
      line += 2.0 * bulk::cubic_spline3d(s, kH) * kH / cells;
    }
    EXPECT_NEAR(bulk::plane_kernel_integral(kH), plane, 1e-8 * plane);
    EXPECT_NEAR(bulk::line_kernel_integral(kH), line, 1e-8 * line);
  }
  double g_max = 0.0;
  for (int k = 0; k <= 100; ++k) g_max = std::max(g_max, table(k * kH / 100.0));
  // Continuum values: peak 4.96e-3 near φ = 0.54 H (bulk_adhesion.hpp), 0 on the surface.
  EXPECT_NEAR(g_max, 4.96e-3, 0.01e-3);
  EXPECT_EQ(table(0.0), 0.0);
  for (double delta : {0.1, 0.3, 0.45, 0.55, 0.7, 0.85, 0.95}) {
    // A particle off the samples' symmetry lines; Akinci's sum at sample spacings H/6 and H/12.
    // Measured: the two differ by up to 2.3% of the peak (at φ = 0.3 H; the annulus H/2 < r < H
    // holds few samples at H/6), the finer one is within 0.4% of the table. Bounds: 3% and 1%.
    const double x[3] = {0.31 * kH, 0.17 * kH, delta * kH};
    const double coarse = akinci_sample_sum(x, up, plane_samples(kH / 6.0, x[0], x[1], 2.1 * kH), kH);
    const double fine = akinci_sample_sum(x, up, plane_samples(kH / 12.0, x[0], x[1], 2.1 * kH), kH);
    EXPECT_NEAR(coarse, fine, 0.03 * g_max) << "φ/H = " << delta;
    EXPECT_NEAR(table(delta * kH), fine, 0.01 * g_max) << "φ/H = " << delta;
  }
  // Beyond the peak only part of the shell H/2 < r < H reaches the plane: g falls to 0 at H.
  for (double delta = 0.55; delta < 0.99; delta += 0.05) EXPECT_GE(table(delta * kH), table((delta + 0.05) * kH));
  EXPECT_EQ(table(kH), 0.0);
  EXPECT_EQ(table(1.5 * kH), 0.0);
  EXPECT_GT(table(0.99 * kH), 0.0);
  // Inside the wall the surface value (0) holds.
  EXPECT_EQ(table(-0.3 * kH), 0.0);
}

TEST(BulkAdhesion, WireTablesAreTheLimitOfAkincisSurfaceSampleSum) {
  // A circular rim of radius 1 m (≫ H) with the dripping deck's wire, a = 1.5 mm against H = 9.2 mm,
  // and the schema's default wire_radius 0 (a line).
  const double H = 0.0092, R = 1.0;
  const SolidAdhesionTable plane(floor_plane(), H);
  double plane_max = 0.0;
  for (int k = 0; k <= 100; ++k) plane_max = std::max(plane_max, plane(k * H / 100.0));
  for (double a : {0.0, 0.0015}) {
    ImplicitSolid rim;
    rim.type = SolidType::kCircularRim;
    rim.name = "rim";
    rim.radius = R;
    rim.wire_radius = a;
    const SolidAdhesionTable table(rim, H);
    double g_max = 0.0;
    for (int k = 0; k <= 100; ++k) g_max = std::max(g_max, table(k * H / 100.0));
    // A wire pulls a good fraction of what a plane does (measured 0.64 for the line, 0.75 for
    // a = 1.5 mm), not a few percent: V_k = 1/ΣW does not count the solid's thickness.
    EXPECT_GT(g_max, 0.5 * plane_max) << a;
    EXPECT_LT(g_max, 1.0 * plane_max) << a;
    // Akinci's sum at sample spacings H/6 and H/12 (along the ring and around the wire: 6 and 12
    // samples around a = 1.5 mm). Measured: they differ by up to 2.7% of g's peak (a line sampled
    // at H/6 has ~10 samples in reach of A's annulus), the finer one is within 1.7% of the table.
    // Bounds: 4% and 2.5%.
    const double outward[3] = {1.0, 0.0, 0.0};
    for (double phi_over_H : {0.1, 0.3, 0.5, 0.6, 0.7, 0.9}) {
      const double x[3] = {R + a + phi_over_H * H, 0.0, 0.0};
      const double coarse = akinci_sample_sum(x, outward, ring_samples(R, a, H / 6.0, 2.1 * H), H);
      const double fine = akinci_sample_sum(x, outward, ring_samples(R, a, H / 12.0, 2.1 * H), H);
      EXPECT_NEAR(coarse, fine, 0.04 * g_max) << "a = " << a << ", φ/H = " << phi_over_H;
      EXPECT_NEAR(table(phi_over_H * H), fine, 0.025 * g_max) << "a = " << a << ", φ/H = " << phi_over_H;
    }
    EXPECT_EQ(table(H), 0.0);
  }
  // A thin cylinder tends to the line.
  ImplicitSolid thin, line;
  thin.type = line.type = SolidType::kCircularRim;
  thin.radius = line.radius = R;
  thin.wire_radius = 1e-4 * H;
  const SolidAdhesionTable t_thin(thin, H), t_line(line, H);
  for (double phi_over_H : {0.3, 0.6, 0.8}) EXPECT_NEAR(t_thin(phi_over_H * H), t_line(phi_over_H * H), 1e-3 * t_line(0.6 * H));
}

TEST(BulkAdhesion, WarnsAboutTightlyCurvedSolids) {
  ImplicitSolid tube, ring, big;
  tube.type = SolidType::kTube;
  tube.name = "tube";
  tube.radius = 0.05;
  ring.type = SolidType::kCircularRim;
  ring.name = "ring";
  ring.radius = 0.2;
  big.type = SolidType::kSquareFrame;
  big.name = "frame";
  big.radius = 0.2;
  const auto w = adhesion_warnings({floor_plane(), tube, ring, big}, 0.01);
  ASSERT_EQ(w.size(), 1u);  // the tube, R = 5 H; the others are 20 H
  EXPECT_NE(w[0].find("tube"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("bulk.adhesion"), std::string::npos) << w[0];
}

TEST(BulkAdhesion, AdhesionWithoutSurfaceTensionIsADeckError) {
  // β is relative to γ_A ∝ γ: with γ = 0 it would silently do nothing.
  const std::string head = "schema_version: 1\nrun: {end_time: 1}\nscene: {type: bulk_block}\nbulk:\n";
  EXPECT_NO_THROW(bulk_params_from_deck(Deck::from_text(head + "  adhesion: 1\n", "b.yaml")));
  EXPECT_NO_THROW(bulk_params_from_deck(Deck::from_text(head + "  surface_tension: 0\n", "b.yaml")));
  try {
    bulk_params_from_deck(Deck::from_text(head + "  surface_tension: 0\n  adhesion: 0.5\n", "b.yaml"));
    ADD_FAILURE() << "accepted adhesion without surface tension";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("b.yaml:6"), std::string::npos) << m;
    EXPECT_NE(m.find("bulk.adhesion"), std::string::npos) << m;
  }
}

TEST(BulkAdhesion, ParticlesNearAPlaneArePulledOntoItAndNotBeyondTheSupport) {
  const std::vector<ImplicitSolid> solids = {floor_plane()};
  const auto tables = make_adhesion_tables(solids, kH);
  // A small drop: a column of particles above the floor, the lowest at φ = 0.2 H, one at 1.2 H.
  const std::vector<double> x = {0.001, 0.002, 0.2 * kH, 0.001, 0.002, 0.5 * kH, 0.001, 0.002, 0.9 * kH,
                                 0.001, 0.002, 1.2 * kH};
  std::vector<double> a(x.size(), 0.0);
  const double coefficient = 3.0;  // β γ_A ρ0 [m/s²]
  add_solid_adhesion(4, x.data(), solids, tables, 0.0, coefficient, a.data());
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a[3 * i], 0.0);
    EXPECT_EQ(a[3 * i + 1], 0.0);
    EXPECT_LT(a[3 * i + 2], 0.0) << i;  // towards the wall (−n)
    EXPECT_DOUBLE_EQ(a[3 * i + 2], -coefficient * tables[0](x[3 * i + 2]));
  }
  EXPECT_LT(a[5], a[8]);  // near the peak (0.54 H) harder than near the support's edge
  EXPECT_LT(a[5], a[2]);  // and harder than close to the surface (g(0) = 0: the samples lie beside it)
  EXPECT_EQ(a[9], 0.0);
  EXPECT_EQ(a[10], 0.0);
  EXPECT_EQ(a[11], 0.0);  // beyond the support: nothing
  // Linear in the coefficient, and off at 0.
  std::vector<double> b(x.size(), 0.0);
  add_solid_adhesion(4, x.data(), solids, tables, 0.0, 2.0 * coefficient, b.data());
  EXPECT_DOUBLE_EQ(b[2], 2.0 * a[2]);
  std::vector<double> c(x.size(), 0.0);
  add_solid_adhesion(4, x.data(), solids, tables, 0.0, 0.0, c.data());
  EXPECT_EQ(c[2], 0.0);
}

TEST(BulkAdhesion, MovingRimPullsTowardsItsWireWhereItIsNow) {
  ImplicitSolid rim;
  rim.type = SolidType::kCircularRim;
  rim.name = "rim";
  rim.center = {0.0, 0.0, 0.0};
  rim.axis = {0.0, 0.0, 1.0};
  rim.radius = 0.1;
  rim.wire_radius = 0.0015;
  rim.velocity = {0.0, 0.0, 0.01};  // m/s along the axis
  const std::vector<ImplicitSolid> solids = {rim};
  const auto tables = make_adhesion_tables(solids, kH);
  // At t = 0.5 s the wire's centre line passes (0.1, 0, 0.005); a particle 4 mm from it, at 45°.
  const double s = 0.004 / std::sqrt(2.0);
  const double x[3] = {0.1 + s, 0.0, 0.005 + s};
  double a[3] = {0.0, 0.0, 0.0};
  add_solid_adhesion(1, x, solids, tables, 0.5, 1.0, a);
  const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  ASSERT_GT(norm, 0.0);
  // Direction: onto the wire's centre line, (−1, 0, −1)/√2, to rounding.
  EXPECT_NEAR(a[0] / norm, -1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(a[1] / norm, 0.0, 1e-12);
  EXPECT_NEAR(a[2] / norm, -1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(norm, tables[0](0.004 - 0.0015), 1e-12 * norm);
  // At t = 0 the wire is 5 mm lower, at (0.1, 0, 0): the pull points there instead.
  double a0[3] = {0.0, 0.0, 0.0}, a2[3] = {0.0, 0.0, 0.0};
  add_solid_adhesion(1, x, solids, tables, 0.0, 1.0, a0);
  const double e0[3] = {0.1 - x[0], 0.0, 0.0 - x[2]};
  const double e0n = std::sqrt(e0[0] * e0[0] + e0[2] * e0[2]);
  const double a0n = std::sqrt(a0[0] * a0[0] + a0[2] * a0[2]);
  ASSERT_GT(a0n, 0.0);
  EXPECT_NEAR(a0[0] / a0n, e0[0] / e0n, 1e-12);
  EXPECT_NEAR(a0[2] / a0n, e0[2] / e0n, 1e-12);
  // At t = 2 s it is 2 cm away (beyond H): nothing.
  add_solid_adhesion(1, x, solids, tables, 2.0, 1.0, a2);
  EXPECT_EQ(a2[0], 0.0);
  EXPECT_EQ(a2[2], 0.0);
}

}  // namespace
}  // namespace tfsph
