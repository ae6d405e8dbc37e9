// Unit tests of the bulk kernels and operators on small hand-made particle sets.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "bulk/bulk_kernels.hpp"
#include "bulk/bulk_operators.hpp"
#include "bulk/bulk_params.hpp"
#include "bulk/bulk_time_step.hpp"
#include "config/deck.hpp"
#include "core/error.hpp"
#include "core/random.hpp"

namespace tfsph {
namespace {

// Every other particle within `radius`, in index order (all owned, no ghosts).
NeighborList brute_force_neighbors(const std::vector<double>& x, double radius) {
  std::vector<std::uint32_t> offset{0}, index;
  const size_t n = x.size() / 3;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      double r2 = 0;
      for (int k = 0; k < 3; ++k) r2 += (x[3 * i + k] - x[3 * j + k]) * (x[3 * i + k] - x[3 * j + k]);
      if (r2 < radius * radius) index.push_back(static_cast<std::uint32_t>(j));
    }
    offset.push_back(static_cast<std::uint32_t>(index.size()));
  }
  return NeighborList::from_csr(offset, index);
}

// A cubic lattice of k³ particles of spacing dx, centred on the origin.
std::vector<double> lattice(int k, double dx) {
  std::vector<double> x;
  for (int c = 0; c < k; ++c)
    for (int b = 0; b < k; ++b)
      for (int a = 0; a < k; ++a)
        for (int i : {a, b, c}) x.push_back((i - 0.5 * (k - 1)) * dx);
  return x;
}

TEST(BulkKernels, CubicSplineIsNormalisedAndTheTableAgrees) {
  const double H = 0.7;
  // Midpoint rule over r with 20000 cells: the error is O(1e-8) for this piecewise cubic.
  double integral = 0;
  const int cells = 20000;
  for (int c = 0; c < cells; ++c) {
    const double r = (c + 0.5) * H / cells;
    integral += 4 * std::numbers::pi * r * r * bulk::cubic_spline3d(r, H) * H / cells;
  }
  EXPECT_NEAR(integral, 1.0, 1e-7);
  const bulk::BulkKernelTable table(H);
  for (double r : {0.0, 0.1, 0.3499, 0.35, 0.5, 0.69}) {
    EXPECT_NEAR(table.cubic(r), bulk::cubic_spline3d(r, H), 1e-13 * bulk::cubic_spline3d(0, H));
    // Finite-difference check of the derivative (central, step 1e-6: error ~1e-10 relative).
    const double e = 1e-6;
    if (r > e && std::fabs(r - 0.35) > e) {
      EXPECT_NEAR(bulk::cubic_spline3d_derivative(r, H), (bulk::cubic_spline3d(r + e, H) - bulk::cubic_spline3d(r - e, H)) / (2 * e),
                  1e-6 * std::fabs(bulk::cubic_spline3d_derivative(0.35, H)));
    }
    EXPECT_NEAR(table.cubic_derivative(r), bulk::cubic_spline3d_derivative(r, H), 1e-12 * table.sigma / H);
    if (r > 0) {
      EXPECT_NEAR(table.spiky_derivative(r), kernels::spiky3d_derivative(r, H), 1e-12 * std::fabs(table.spiky_gradient) * H * H);
      EXPECT_NEAR(table.cohesion(r), bulk::akinci_cohesion(r, H), 1e-12 * table.cohesion_factor * std::pow(H, 6));
    }
  }
  EXPECT_EQ(bulk::cubic_spline3d(H, H), 0.0);
  EXPECT_EQ(bulk::akinci_cohesion(H, H), 0.0);
}

TEST(BulkKernels, CohesionSplineShapeAndFourthMoment) {
  const double H = 2.0;
  // Akinci's C: repulsive (< 0) near 0, attractive beyond, continuous at H/2, peak value at H/2.
  EXPECT_LT(bulk::akinci_cohesion(0.1 * H, H), 0.0);
  EXPECT_GT(bulk::akinci_cohesion(0.3 * H, H), 0.0);
  const double peak = 32.0 / (std::numbers::pi * std::pow(H, 9)) * std::pow(H, 6) / 64.0;
  EXPECT_NEAR(bulk::akinci_cohesion(0.5 * H, H), peak, 1e-14);
  EXPECT_NEAR(bulk::akinci_cohesion(0.5 * H * (1 + 1e-9), H), peak, 1e-8 * peak);
  // ∫ s⁴ c(s) ds by the midpoint rule (200000 cells, error ~1e-12) against the exact 21/28160.
  double moment = 0;
  const int cells = 200000;
  for (int c = 0; c < cells; ++c) {
    const double s = (c + 0.5) / cells;
    moment += std::pow(s, 4) * bulk::akinci_cohesion(s * H, H) * std::numbers::pi * H * H * H / 32.0 / cells;
  }
  EXPECT_NEAR(moment, bulk::kCohesionFourthMoment, 1e-10);
  // The Kirkwood–Buff inverse: γ = 4 ρ0² H² J γ_A.
  const double gA = bulk::akinci_gamma_from_surface_tension(0.072, 1000, 1e-3);
  EXPECT_NEAR(4 * 1000.0 * 1000.0 * 1e-6 * bulk::kCohesionFourthMoment * gA, 0.072, 1e-15);
}

TEST(BulkOperators, LatticeInteriorIsAtRestDensityAndTheNormalVanishesThere) {
  const double dx = 1e-3, H = 2.3 * dx, rho0 = 1000;
  const std::vector<double> x = lattice(9, dx);
  const size_t n = x.size() / 3;
  // m = ρ0/S, S the kernel sum over the infinite lattice (what BulkSolver::lattice_mass does).
  double S = 0;
  for (int a = -3; a <= 3; ++a)
    for (int b = -3; b <= 3; ++b)
      for (int c = -3; c <= 3; ++c) S += bulk::cubic_spline3d(dx * std::sqrt(double(a * a + b * b + c * c)), H);
  std::vector<double> m(n, rho0 / S), rho(n), normal(3 * n);
  const NeighborList nl = brute_force_neighbors(x, H);
  compute_bulk_density(n, x.data(), m.data(), nl, H, rho.data());
  compute_bulk_normals(n, x.data(), m.data(), rho.data(), nl, H, normal.data());
  const size_t centre = n / 2;  // (4, 4, 4): more than H from every face
  EXPECT_NEAR(rho[centre], rho0, 1e-10 * rho0);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(normal[3 * centre + k], 0.0, 1e-12);
  // A face-centre particle (z = min): its own layer and the half-space above, so between half and
  // 0.85 of ρ0 (0.80 here); normal along +z (into the fluid), |n| ~ 1 (1.3 on this lattice; the gap
  // to the next layer, < 0.45, is what tools/bulk_shape.py relies on).
  const size_t face = 4 + 9 * 4;
  EXPECT_LT(rho[face], 0.85 * rho0);
  EXPECT_GT(rho[face], 0.5 * rho0);
  EXPECT_GT(normal[3 * face + 2], 0.9);
  EXPECT_LT(normal[3 * face + 2], 1.6);
  EXPECT_NEAR(normal[3 * face], 0.0, 1e-12);
  const size_t below = face + 81;  // one layer in
  EXPECT_LT(std::hypot(normal[3 * below], normal[3 * below + 1], normal[3 * below + 2]), 0.45);
}

TEST(BulkOperators, StateEquations) {
  BulkParams p;
  p.density = 1000;
  p.sound_speed = 5;
  const double rho[3] = {990.0, 1000.0, 1010.0};
  double pressure[3];
  p.clamp_negative_pressure = false;
  compute_bulk_pressure(3, rho, p, pressure);
  EXPECT_NEAR(pressure[0], -250.0, 1e-9);  // ρ0 c² (0.99 − 1)
  EXPECT_DOUBLE_EQ(pressure[1], 0.0);
  EXPECT_NEAR(pressure[2], 250.0, 1e-9);
  p.clamp_negative_pressure = true;
  p.state_equation = StateEquation::kTait;
  compute_bulk_pressure(3, rho, p, pressure);
  EXPECT_EQ(pressure[0], 0.0);
  EXPECT_NEAR(pressure[2], 1000.0 * 25 / 7 * (std::pow(1.01, 7) - 1), 1e-9);
  // Tait and linear agree to first order: 25000·0.01 = 250, Tait 250·(1 + 3·0.01 + ...).
  EXPECT_NEAR(pressure[2], 250.0, 0.04 * 250.0);
}

TEST(BulkOperators, TensilePressureLimitIsAFloorAtMinusTauRho0C2) {
  // ρ0 c² = 25000 Pa; densities from empty (the linear law's own floor −ρ0c²) to compressed.
  BulkParams p;
  p.density = 1000;
  p.sound_speed = 5;
  p.clamp_negative_pressure = false;
  const double rho[5] = {0.0, 500.0, 990.0, 1000.0, 1010.0};
  double unlimited[5], limited[5];
  compute_bulk_pressure(5, rho, p, unlimited);
  EXPECT_EQ(unlimited[0], -25000.0);
  p.tensile_pressure_limit = 0.1;  // floor −2500 Pa: cuts the 500 and 0 kg/m³ rows only
  compute_bulk_pressure(5, rho, p, limited);
  EXPECT_EQ(limited[0], -2500.0);
  EXPECT_EQ(limited[1], -2500.0);   // unlimited −12500
  EXPECT_EQ(limited[2], unlimited[2]);  // −250, above the floor
  EXPECT_EQ(limited[3], 0.0);
  EXPECT_EQ(limited[4], unlimited[4]);
  p.tensile_pressure_limit = 0.0;  // τ = 0 is the clamp
  compute_bulk_pressure(5, rho, p, limited);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(limited[i], 0.0);
  // Tait: its own floor −ρ0c²/k lies above −τρ0c² for τ > 1/k, so τ = 0.5 changes nothing, 0.1 cuts.
  p.state_equation = StateEquation::kTait;
  p.tensile_pressure_limit = 1.0;
  compute_bulk_pressure(5, rho, p, unlimited);
  EXPECT_NEAR(unlimited[0], -25000.0 / 7, 1e-9);
  p.tensile_pressure_limit = 0.5;
  compute_bulk_pressure(5, rho, p, limited);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(limited[i], unlimited[i]);
  p.tensile_pressure_limit = 0.1;
  compute_bulk_pressure(5, rho, p, limited);
  EXPECT_EQ(limited[0], -2500.0);
  EXPECT_EQ(limited[2], unlimited[2]);
}

TEST(BulkOperators, TensilePressureLimitOfOneChangesNoBit) {
  // τ = 1 is the default of every deck: it must leave every pressure as the state equation gives
  // it, to the bit, for densities from empty to twice ρ0 (the linear law's own floor is −ρ0c²,
  // reached exactly at ρ = 0; Tait's is −ρ0c²/k).
  const CounterRandom random(11);
  std::vector<double> rho(2001);
  for (size_t i = 0; i < rho.size(); ++i) rho[i] = 2.0 * 1000.0 * random.uniform(i, 0, RandomStream::kTest);
  rho[0] = 0.0;
  for (StateEquation law : {StateEquation::kLinear, StateEquation::kTait}) {
    BulkParams p;
    p.density = 1000;
    p.sound_speed = 5;
    p.clamp_negative_pressure = false;
    p.state_equation = law;
    std::vector<double> pressure(rho.size());
    compute_bulk_pressure(rho.size(), rho.data(), p, pressure.data());
    for (size_t i = 0; i < rho.size(); ++i) {
      const double ratio = rho[i] / p.density;
      const double expected = law == StateEquation::kLinear
                                  ? p.density * 25.0 * (ratio - 1.0)
                                  : p.density * 25.0 / p.tait_exponent * (std::pow(ratio, p.tait_exponent) - 1.0);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(pressure[i]), std::bit_cast<std::uint64_t>(expected)) << i << " ρ " << rho[i];
    }
  }
}

TEST(BulkOperators, TensilePressureLimitNeedsTheClampOffAndAFraction) {
  // Under the clamp (p >= 0) a limit below 1 would do nothing: an error naming the key and its line.
  const std::string head = "schema_version: 1\nrun: {end_time: 1}\nscene: {type: bulk_block}\nbulk:\n";
  EXPECT_EQ(bulk_params_from_deck(Deck::from_text(head + "  clamp_negative_pressure: false\n  tensile_pressure_limit: 0.1\n",
                                                  "b.yaml")).tensile_pressure_limit, 0.1);
  EXPECT_EQ(bulk_params_from_deck(Deck::from_text(head + "  density: 1000\n", "b.yaml")).tensile_pressure_limit, 1.0);
  const auto message = [&](const std::string& body) -> std::string {
    try {
      bulk_params_from_deck(Deck::from_text(head + body, "b.yaml"));
    } catch (const Error& e) {
      return e.what();
    }
    return "accepted";
  };
  const std::string clamped = message("  clamp_negative_pressure: true\n  tensile_pressure_limit: 0.1\n");
  EXPECT_NE(clamped.find("b.yaml:6"), std::string::npos) << clamped;
  EXPECT_NE(clamped.find("bulk.clamp_negative_pressure"), std::string::npos) << clamped;
  const std::string range = message("  clamp_negative_pressure: false\n  tensile_pressure_limit: 1.5\n");
  EXPECT_NE(range.find("bulk.tensile_pressure_limit"), std::string::npos) << range;
  EXPECT_NE(range.find("[0, 1]"), std::string::npos) << range;
}

TEST(BulkOperators, PairForcesConserveMomentum) {
  // A jittered lattice with random velocities, densities and pressures: every pair term is
  // antisymmetric, so Σ m_i a_i vanishes up to rounding (relative to Σ m_i |a_i|).
  const double dx = 1e-3, H = 2.3 * dx;
  std::vector<double> x = lattice(6, dx);
  const size_t n = x.size() / 3;
  const CounterRandom random(3);
  std::vector<double> u(3 * n), m(n), rho(n), p(n), normal(3 * n), a(3 * n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      x[3 * i + k] += 0.2 * dx * (random.uniform(i, 0, RandomStream::kTest, k) - 0.5);
      u[3 * i + k] = random.uniform(i, 1, RandomStream::kTest, k) - 0.5;
      normal[3 * i + k] = random.uniform(i, 2, RandomStream::kTest, k) - 0.5;
    }
    m[i] = 1e-6 * (1 + 0.1 * random.uniform(i, 3, RandomStream::kTest, 0));
    rho[i] = 1000 * (1 + 0.05 * random.uniform(i, 3, RandomStream::kTest, 1));
    p[i] = 100 * random.uniform(i, 3, RandomStream::kTest, 2);
  }
  const NeighborList nl = brute_force_neighbors(x, H);
  BulkForceInput in;
  in.n_owned = n;
  in.x = x.data();
  in.velocity = u.data();
  in.mass = m.data();
  in.density = rho.data();
  in.pressure = p.data();
  in.normal = normal.data();
  in.neighbors = &nl;
  in.H = H;
  in.viscosity = 0.1;
  in.gamma_akinci = 5.0;
  in.curvature_weight = 0.01;
  for (unsigned term : {kBulkPressureForce, kBulkViscousForce, kBulkCohesionForce, kBulkCurvatureForce}) {
    std::fill(a.begin(), a.end(), 0.0);
    add_bulk_forces(in, term, a.data());
    double total[3] = {0, 0, 0}, scale = 0;
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k) {
        total[k] += m[i] * a[3 * i + k];
        scale += m[i] * std::fabs(a[3 * i + k]);
      }
    EXPECT_GT(scale, 0.0) << "term " << term;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(total[k], 0.0, 1e-13 * scale) << "term " << term;
  }
}

TEST(BulkOperators, ViscosityDampsRelativeMotionAndPressurePushesApart) {
  // Two particles: the viscous force opposes u_i − u_j; positive pressure repels.
  const double H = 1.0;
  std::vector<double> x = {0, 0, 0, 0.5, 0, 0}, u = {0, 1, 0, 0, -1, 0}, m = {1, 1}, rho = {1, 1}, p = {1, 1},
                      normal(6, 0.0), a(6, 0.0);
  const NeighborList nl = brute_force_neighbors(x, H);
  BulkForceInput in;
  in.n_owned = 2;
  in.x = x.data();
  in.velocity = u.data();
  in.mass = m.data();
  in.density = rho.data();
  in.pressure = p.data();
  in.normal = normal.data();
  in.neighbors = &nl;
  in.H = H;
  in.viscosity = 1;
  add_bulk_forces(in, kBulkViscousForce, a.data());
  EXPECT_LT(a[1], 0.0);
  EXPECT_GT(a[4], 0.0);
  std::fill(a.begin(), a.end(), 0.0);
  add_bulk_forces(in, kBulkPressureForce, a.data());
  EXPECT_LT(a[0], 0.0);
  EXPECT_GT(a[3], 0.0);
}

TEST(BulkTimeStep, Limits) {
  BulkParams p;
  p.density = 1000;
  p.sound_speed = 5;
  p.viscosity = 0.1;
  p.surface_tension = 0.07;
  p.kernel_radius = 2;
  p.cfl = 0.2;
  const BulkTimeStepLimits l = bulk_time_step_limits(p, 1e-3, 1.0);
  EXPECT_DOUBLE_EQ(l.sound, 0.2 * 2e-3 / 6.0);
  EXPECT_DOUBLE_EQ(l.viscous, 0.125 * 0.25 * 4e-6 * 1000 / 0.1);
  EXPECT_DOUBLE_EQ(l.surface_tension, std::sqrt(1000 * 1e-9 / (2 * std::numbers::pi * 0.07)));
  EXPECT_DOUBLE_EQ(l.dt(), l.sound);
  p.viscosity = 0;
  p.surface_tension = 0;
  EXPECT_TRUE(std::isinf(bulk_time_step_limits(p, 1e-3, 0).viscous));
}

}  // namespace
}  // namespace tfsph
