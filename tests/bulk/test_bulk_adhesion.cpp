// Unit tests of the bulk particles' adhesion to implicit solids (Akinci et al. 2013 eqs. 6–7 in the
// continuum limit, bulk/bulk_adhesion.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bulk/bulk_adhesion.hpp"

namespace tfsph {
namespace {

constexpr double kH = 0.01;  // support [m]

// Akinci's own sum over boundary samples (eq. 6 with β_A m_i = 1, Ψ_k = ρ0 V_k, ρ0 = 1): samples
// at the centres of the cubes of side `d` whose centre lies inside the solid; returns the force
// component along `dir`. `inside(y)` tells whether y is in the solid; H the support.
template <class Inside>
double sample_sum(const double* x, const double* dir, double d, double H, Inside inside) {
  const int reach = static_cast<int>(std::ceil(H / d)) + 1;
  double sum = 0.0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c) {
        const double y[3] = {x[0] + (a + 0.5) * d, x[1] + (b + 0.5) * d, x[2] + (c + 0.5) * d};
        if (!inside(y)) continue;
        const double e[3] = {x[0] - y[0], x[1] - y[1], x[2] - y[2]};
        const double r = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        const double A = bulk::akinci_adhesion_kernel(r, H);
        if (A == 0.0) continue;
        // F = −Σ Ψ A r̂; its component along −dir (towards the solid) is the positive g.
        sum += A * (e[0] * dir[0] + e[1] * dir[1] + e[2] * dir[2]) / r * d * d * d;
      }
  return sum;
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

TEST(BulkAdhesion, PlaneMatchesAkincisSampleSum) {
  const SolidAdhesionTable table(floor_plane(), kH);
  const double up[3] = {0.0, 0.0, 1.0};
  // Samples of side H/40 (~1.3e5 in reach). Halving the side changes the sums by < 0.3% of g(0),
  // so 1% of g(0) bounds the sampling error of the reference plus the table's interpolation.
  const double d = kH / 40.0;
  const double g0 = table(0.0);
  EXPECT_GT(g0, 0.0);
  for (double delta : {0.0, 0.15, 0.3, 0.45, 0.6, 0.8, 0.95}) {
    const double x[3] = {0.0, 0.0, delta * kH};
    const double ref = sample_sum(x, up, d, kH, [](const double* y) { return y[2] < 0.0; });
    EXPECT_NEAR(table(delta * kH), ref, 0.01 * g0) << "φ/H = " << delta;
  }
  // Deeper than H/2 only part of the shell H/2 < r < H reaches the solid: g falls monotonically.
  for (double delta = 0.0; delta < 0.99; delta += 0.05) EXPECT_GE(table(delta * kH), table((delta + 0.05) * kH));
  EXPECT_EQ(table(kH), 0.0);
  EXPECT_EQ(table(1.5 * kH), 0.0);
  EXPECT_GT(table(0.99 * kH), 0.0);
  // Inside the wall the surface value holds.
  EXPECT_EQ(table(-0.3 * kH), g0);
}

TEST(BulkAdhesion, WireMatchesAkincisSampleSum) {
  // A circular rim of radius 1 m (≫ H) with the dripping deck's wire: a = 1.5 mm against H = 9.2 mm.
  const double H = 0.0092, a = 0.0015;
  ImplicitSolid rim;
  rim.type = SolidType::kCircularRim;
  rim.name = "rim";
  rim.center = {0.0, 0.0, 0.0};
  rim.axis = {0.0, 0.0, 1.0};
  rim.radius = 1.0;
  rim.wire_radius = a;
  const SolidAdhesionTable table(rim, H);
  const SolidAdhesionTable plane(floor_plane(), H);
  // The sample sum with the ring's own inside test, samples of a/10 (halving them changes the
  // sums by < 1%; the ring's curvature over H, H/R ~ 1%, is below that too): 3% of g's maximum.
  const double d = a / 10.0;
  double g_max = 0.0;
  for (int k = 0; k <= 100; ++k) g_max = std::max(g_max, table(k * H / 100.0));
  const double outward[3] = {1.0, 0.0, 0.0};
  auto inside = [&](const double* y) {
    const double rho = std::sqrt(y[0] * y[0] + y[1] * y[1]);
    return (rho - 1.0) * (rho - 1.0) + y[2] * y[2] < a * a;
  };
  for (double phi_over_H : {0.0, 0.1, 0.3, 0.5, 0.7}) {
    const double x[3] = {1.0 + a + phi_over_H * H, 0.0, 0.0};
    const double ref = sample_sum(x, outward, d, H, inside);
    EXPECT_NEAR(table(phi_over_H * H), ref, 0.03 * g_max) << "φ/H = " << phi_over_H;
  }
  // A wire thinner than H/2 pulls hardest from about 3H/4 (A vanishes below H/2), and far less
  // than a plane: ~ its cross-section πa² against the half-ball's H³.
  EXPECT_LT(table(0.0), table(0.5 * H));
  EXPECT_LT(g_max, 0.5 * plane(0.0));
  EXPECT_EQ(table(H), 0.0);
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
  EXPECT_LT(a[2], a[5]);  // nearer pulls harder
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
