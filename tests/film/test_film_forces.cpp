// Pressure (eq. 20), κ_h and the forces of Algorithm 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "core/exact_sum.hpp"
#include "core/random.hpp"
#include "film/film_forces.hpp"
#include "film/film_operators.hpp"
#include "film/film_params.hpp"
#include "film/pressure.hpp"
#include "film_test_support.hpp"
#include "kernels/kernels2d.hpp"
#include "neighbors/cell_list.hpp"

namespace tfsph {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct Film {
  testing::Layout layout;
  std::vector<double> V, m, h, u, p, gamma, zeta;
  NeighborList list;
  FilmNeighborRule rule{};
  size_t n = 0;
  double rho = 1000.0;

  FilmForceInput input() const {
    FilmForceInput in;
    in.n_owned = n;
    in.x = layout.x.data();
    in.normal = layout.normal.data();
    in.velocity = u.data();
    in.half_volume = V.data();
    in.mass = m.data();
    in.h = h.data();
    in.pressure = p.data();
    in.gamma = gamma.data();
    in.vorticity = zeta.data();
    in.neighbors = &list;
    in.rule = rule;
    return in;
  }
};

// Flat n×n patch, spacing 1 cm, H = 4Δx, uniform h = h0 and V = h0Δx² unless changed.
Film flat(int side, double jitter = 0.0) {
  Film film;
  film.layout = testing::square_patch(side, 0.01, 0.0, jitter, 7);
  film.n = film.layout.size();
  const double h0 = 4e-7;
  film.V.assign(film.n, h0 * 1e-4);
  film.h.assign(film.n, h0);
  film.m.assign(film.n, film.rho * h0 * 1e-4);
  film.u.assign(3 * film.n, 0.0);
  film.p.assign(film.n, 0.0);
  film.gamma.assign(film.n, 0.07);
  film.zeta.assign(film.n, 0.0);
  film.rule = {0.04, 0.2};
  std::vector<std::uint64_t> ids(film.n);
  for (size_t i = 0; i < film.n; ++i) ids[i] = i;
  film.list = build_neighbor_list(film.layout.x, film.n, ids, film.rule.support);
  return film;
}

bool interior(const Film& film, size_t i, double half_side) {
  const double* x = &film.layout.x[3 * i];
  return std::max(std::fabs(x[0]), std::fabs(x[1])) < half_side - film.rule.support - 1e-9;
}

// ½ Σ_j A_j |W'| r, the lattice's kernel moment (see test_film_operators).
double moment(const Film& film, size_t i) {
  double m = 0.0;
  for (std::uint32_t j : film.list.of(i)) {
    double r[3];
    vec3::sub(&film.layout.x[3 * i], &film.layout.x[3 * j], r);
    const double d = vec3::norm(r);
    m += film.V[j] / film.h[j] * -kernels::spiky2d_derivative(d, film.rule.support) * d;
  }
  return 0.5 * m;
}

// ---------------------------------------------------------------------------------------------
// Pressure

TEST(FilmPressure, StateEquationTermsAndSigns) {
  FilmParams params;
  params.gamma0 = 0.05;
  params.rest_half_thickness = 5e-7;
  params.alpha_h = 0.3;
  params.alpha_k = 2.0;
  params.alpha_d = 0.5;
  params.viscosity = 2e-3;
  const PressureCoefficients c = pressure_coefficients(params);
  EXPECT_DOUBLE_EQ(c.height_stiffness, 0.3 * 0.05 / 5e-7);  // α_h ρc², c² = γ0/(ρh0)
  EXPECT_DOUBLE_EQ(c.curvature_factor, 4.0);
  EXPECT_DOUBLE_EQ(c.divergence_factor, 2.0 * 0.5 * 2e-3);
  const double h[4] = {5e-7, 1e-6, 5e-7, 5e-7}, gamma[4] = {0.05, 0.05, 0.04, 0.05};
  const double kappa_h[4] = {0.0, 0.0, -3.0, 0.0}, div[4] = {0.0, 0.0, 0.0, -2.0};
  double p[4];
  PressureCoefficients with_offset = c;
  with_offset.height_offset = true;
  compute_pressure(4, h, gamma, kappa_h, div, with_offset, p);
  EXPECT_DOUBLE_EQ(p[0], 0.0);                           // rest thickness: no pressure
  EXPECT_DOUBLE_EQ(p[1], c.height_stiffness);            // twice as thick
  EXPECT_DOUBLE_EQ(p[2], 4.0 * 0.04 * 3.0);              // a bump top (κ_h < 0) pushes outward
  EXPECT_DOUBLE_EQ(p[3], 2.0 * 0.5 * 2e-3 * 2.0);        // compression is resisted
  compute_pressure(4, h, gamma, kappa_h, div, c, p);
  EXPECT_DOUBLE_EQ(p[0], c.height_stiffness);            // background pressure without the −1
}

TEST(FilmPressure, KappaHIsHalfTheLaplacianOfH) {
  Film film = flat(25);
  const double h0 = 4e-7, curvature = 50.0;  // h = h0 (1 + c|x|²), ∇²h = 4 c h0
  for (size_t i = 0; i < film.n; ++i) {
    const double* x = &film.layout.x[3 * i];
    film.h[i] = h0 * (1.0 + curvature * (x[0] * x[0] + x[1] * x[1]));
    film.V[i] = film.h[i] * 1e-4;  // keeps A_j = Δx²
  }
  std::vector<double> kappa_h(film.n);
  compute_kappa_h(film.n, film.layout.x.data(), film.layout.normal.data(), film.V.data(), film.h.data(), film.list,
                  film.rule, kappa_h.data());
  for (size_t i = 0; i < film.n; ++i) {
    if (!interior(film, i, 0.12)) continue;
    // Exact on the lattice up to its kernel moment (test_film_operators); round-off of terms of
    // size h0 c r² 2|W'|/r A ≈ 1e-6 allows 1e-15.
    EXPECT_NEAR(kappa_h[i], 0.5 * 4.0 * curvature * h0 * moment(film, i), 1e-15);
  }
}

// ---------------------------------------------------------------------------------------------
// Tangential forces

TEST(FilmForces, PressureForceIsMinusTheGradientOverRho) {
  Film film = flat(25);
  const double p0 = 30.0, g[2] = {200.0, -50.0};  // Pa, Pa/m
  for (size_t i = 0; i < film.n; ++i) film.p[i] = p0 + g[0] * film.layout.x[3 * i] + g[1] * film.layout.x[3 * i + 1];
  std::vector<double> a(3 * film.n, 0.0);
  add_tangential_forces(film.input(), kPressureForce, a.data());
  for (size_t i = 0; i < film.n; ++i) {
    if (!interior(film, i, 0.12)) continue;
    const double m = moment(film, i);
    // a = −∇p/ρ up to the lattice moment. The pair terms 2p A|∇W|/ρ (Σ_j A|∇W| ≈ 5/H) cancel
    // by the lattice's symmetry, which holds only to the rounding of the lattice positions, so
    // allow 64 eps of their sum.
    const double tolerance = 64 * kEps * 2.0 * (p0 + 0.12 * std::hypot(g[0], g[1])) * 5.0 / film.rule.support / film.rho;
    EXPECT_NEAR(a[3 * i], -m * g[0] / film.rho, tolerance);
    EXPECT_NEAR(a[3 * i + 1], -m * g[1] / film.rho, tolerance);
    EXPECT_EQ(a[3 * i + 2], 0.0);
  }
}

// Pairwise sum of |F_ij| of the pressure force: the scale of its round-off.
double pressure_pair_magnitude(const Film& film) {
  double total = 0.0;
  for (size_t i = 0; i < film.n; ++i) {
    FilmPair pair;
    for (std::uint32_t j : film.list.of(i)) {
      if (!film_pair(film.rule, &film.layout.x[3 * i], &film.layout.normal[3 * i], &film.layout.x[3 * j],
                     &film.layout.normal[3 * j], pair))
        continue;
      double grad[3];
      spiky_gradient(pair, film.rule.support, grad);
      total += film.V[i] * film.V[j] * 0.5 * (film.h[i] + film.h[j]) *
               std::fabs(film.p[i] / (film.h[i] * film.h[i]) + film.p[j] / (film.h[j] * film.h[j])) * vec3::norm(grad);
    }
  }
  return total;
}

TEST(FilmForces, PressureAndViscosityConserveMomentumOnAFlatFilm) {
  // Jittered particles with random h, V, p and in-plane velocities: the total force must vanish
  // to round-off, which eq. (13)'s h_i prefactor would not give (checked at the end).
  Film film = flat(30, 0.3);
  const CounterRandom random(3);
  const double h0 = 4e-7;
  for (size_t i = 0; i < film.n; ++i) {
    film.h[i] = h0 * (1.0 + 0.3 * random.uniform(i, 0, RandomStream::kTest, 0));
    film.V[i] = film.h[i] * 1e-4 * (1.0 + 0.2 * random.uniform(i, 0, RandomStream::kTest, 1));
    film.m[i] = film.rho * film.V[i];
    film.p[i] = 100.0 * (random.uniform(i, 0, RandomStream::kTest, 2) - 0.3);
    film.u[3 * i] = random.uniform(i, 0, RandomStream::kTest, 3) - 0.5;
    film.u[3 * i + 1] = random.uniform(i, 0, RandomStream::kTest, 4) - 0.5;
  }
  std::vector<double> a(3 * film.n, 0.0);
  add_tangential_forces(film.input(), kPressureForce, a.data());
  ExactAccumulator total[3];
  double force_scale = 0.0;
  for (size_t i = 0; i < film.n; ++i)
    for (int k = 0; k < 3; ++k) {
      total[k].add(film.m[i] * a[3 * i + k]);
      force_scale += std::fabs(film.m[i] * a[3 * i + k]);
    }
  const double pair_scale = pressure_pair_magnitude(film);
  // Each f_i sums up to ~60 pair terms (error <= 60 eps Σ_j |F_ij|) and is divided by m and
  // multiplied back (2 eps |f_i|): |Σ f_i| <= 64 eps Σ_ij |F_ij|.
  for (int k = 0; k < 3; ++k) EXPECT_LE(std::fabs(total[k].value()), 64 * kEps * pair_scale) << "component " << k;
  std::printf("pressure force: |Σf| = %.2e, %.2e, Σ|F_ij| = %.2e, Σ|f_i| = %.2e\n", total[0].value(), total[1].value(),
              pair_scale, force_scale);

  // Eq. (13) verbatim (h_i instead of the pair mean) leaves a net force of order Δh/h.
  ExactAccumulator verbatim[2];
  for (size_t i = 0; i < film.n; ++i) {
    double f[2] = {0.0, 0.0};
    FilmPair pair;
    for (std::uint32_t j : film.list.of(i)) {
      if (!film_pair(film.rule, &film.layout.x[3 * i], &film.layout.normal[3 * i], &film.layout.x[3 * j],
                     &film.layout.normal[3 * j], pair))
        continue;
      double grad[3];
      spiky_gradient(pair, film.rule.support, grad);
      const double c = film.V[i] * film.h[i] * film.V[j] *
                       (film.p[i] / (film.h[i] * film.h[i]) + film.p[j] / (film.h[j] * film.h[j]));
      f[0] -= c * grad[0];
      f[1] -= c * grad[1];
    }
    verbatim[0].add(f[0]);
    verbatim[1].add(f[1]);
  }
  EXPECT_GT(std::hypot(verbatim[0].value(), verbatim[1].value()), 1e6 * 64 * kEps * pair_scale);

  // Viscosity: antisymmetric pair terms as well.
  std::vector<double> av(3 * film.n, 0.0);
  FilmForceInput in = film.input();
  in.viscosity = 1e-3;
  add_tangential_forces(in, kViscousForce, av.data());
  ExactAccumulator viscous[3];
  double viscous_scale = 0.0;
  for (size_t i = 0; i < film.n; ++i)
    for (int k = 0; k < 3; ++k) {
      viscous[k].add(film.m[i] * av[3 * i + k]);
      viscous_scale += std::fabs(film.m[i] * av[3 * i + k]);
    }
  // Σ_j |F_ij| is at most ~60/2 times Σ_i |f_i| for random velocities; 64 eps × 100 Σ|f_i| is a
  // loose but still round-off-sized bound.
  for (int k = 0; k < 3; ++k) EXPECT_LE(std::fabs(viscous[k].value()), 6400 * kEps * viscous_scale) << k;
}

TEST(FilmForces, MarangoniFollowsTheSurfaceTensionGradient) {
  Film film = flat(25);
  const double g[2] = {-0.5, 0.25};  // N/m²
  for (size_t i = 0; i < film.n; ++i)
    film.gamma[i] = 0.07 + g[0] * film.layout.x[3 * i] + g[1] * film.layout.x[3 * i + 1];
  std::vector<double> a(3 * film.n, 0.0);
  add_tangential_forces(film.input(), kMarangoniForce, a.data());
  for (size_t i = 0; i < film.n; ++i) {
    if (!interior(film, i, 0.12)) continue;
    const double m = moment(film, i), scale = 1.0 / (film.rho * film.h[i]);  // a = ∇γ/(ρh)
    EXPECT_NEAR(a[3 * i], m * g[0] * scale, 1e-12 * std::fabs(g[0] * scale));
    EXPECT_NEAR(a[3 * i + 1], m * g[1] * scale, 1e-12 * std::fabs(g[0] * scale));
  }
}

TEST(FilmForces, ViscosityIsNuTimesTheTangentialLaplacian) {
  Film film = flat(25);
  const double mu = 2e-3, nu = mu / film.rho;
  // u = (y², 0, y²): ∇²u_x = 2; the normal component is projected out (Alg. 2 line 7).
  for (size_t i = 0; i < film.n; ++i) {
    const double y = film.layout.x[3 * i + 1];
    film.u[3 * i] = y * y;
    film.u[3 * i + 2] = y * y;
  }
  std::vector<double> a(3 * film.n, 0.0);
  FilmForceInput in = film.input();
  in.viscosity = mu;
  add_tangential_forces(in, kViscousForce, a.data());
  for (size_t i = 0; i < film.n; ++i) {
    if (!interior(film, i, 0.12)) continue;
    // On the 4-fold lattice Σ A (Δy)² 2|W'|/r = 2 × moment, as for ∇²|x|² = 4 × moment.
    EXPECT_NEAR(a[3 * i], nu * 2.0 * moment(film, i), 1e-12 * nu);
    EXPECT_NEAR(a[3 * i + 1], 0.0, 1e-12 * nu);
    EXPECT_NEAR(a[3 * i + 2], 0.0, 1e-12 * nu);
  }
  // A uniform velocity feels no viscosity.
  for (size_t i = 0; i < film.n; ++i) film.u[3 * i] = 0.3, film.u[3 * i + 1] = -0.1, film.u[3 * i + 2] = 0.0;
  std::fill(a.begin(), a.end(), 0.0);
  in = film.input();
  in.viscosity = mu;
  add_tangential_forces(in, kViscousForce, a.data());
  for (double ak : a) EXPECT_EQ(ak, 0.0);
}

TEST(FilmForces, VorticityConfinementTurnsNeighboursAroundAVortex) {
  Film film = flat(15);
  const size_t centre = 7 * 15 + 7;
  const double zeta = 2.0, c_zeta = 0.5;
  film.zeta[centre] = zeta;
  std::vector<double> a(3 * film.n, 0.0);
  FilmForceInput in = film.input();
  in.vorticity_confinement = c_zeta;
  add_tangential_forces(in, kVorticityForce, a.data());
  const double H = film.rule.support;
  size_t checked = 0;
  for (std::uint32_t j : film.list.of(centre)) {
    double r[3];  // r~_jc = x_j − x_c
    vec3::sub(&film.layout.x[3 * j], &film.layout.x[3 * centre], r);
    const double d = vec3::norm(r);
    if (!(d < H)) continue;
    // a_j = c_ζ A_c W(r) ζ|ζ| (n × r~_jc): counter-clockwise about n for ζ > 0.
    const double expect = c_zeta * 1e-4 * kernels::quintic2d(d, H) * zeta * zeta;
    EXPECT_NEAR(a[3 * j], expect * -r[1], 1e-14);
    EXPECT_NEAR(a[3 * j + 1], expect * r[0], 1e-14);
    ++checked;
  }
  EXPECT_GT(checked, 40u);
  // A uniform vorticity gives no net turning in the interior.
  std::fill(film.zeta.begin(), film.zeta.end(), zeta);
  std::fill(a.begin(), a.end(), 0.0);
  in = film.input();
  in.vorticity_confinement = c_zeta;
  add_tangential_forces(in, kVorticityForce, a.data());
  EXPECT_NEAR(vec3::norm(&a[3 * centre]), 0.0, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Normal and external forces

TEST(FilmForces, CapillaryAccelerationIs2GammaKappaOverRhoH) {
  const double n[6] = {0, 0, 1, 1, 0, 0}, V[2] = {2e-10, 4e-10}, h[2] = {4e-7, 8e-7};
  const double m[2] = {1000 * 2e-10, 1000 * 4e-10}, gamma[2] = {0.02, 0.03}, two_kappa[2] = {-2.5, 1.0};
  double a[6] = {0, 0, 0, 0, 0, 0};
  add_capillary_force(2, n, V, m, h, gamma, two_kappa, a);
  EXPECT_DOUBLE_EQ(a[2], 0.02 * -2.5 / (1000 * 4e-7));  // 2γκ_c/(ρh) along n
  EXPECT_DOUBLE_EQ(a[3], 0.03 * 1.0 / (1000 * 8e-7));
  EXPECT_EQ(a[0], 0.0);
}

TEST(FilmForces, GravityImpulsesAndPeriodicForce) {
  const double x[9] = {0, 0, 1, 0.05, 0, 1, 0.5, 0, 1}, n[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  double a[9] = {};
  add_gravity(3, {0.0, -9.8, 0.0}, a);
  EXPECT_EQ(a[1], -9.8);
  EXPECT_EQ(a[7], -9.8);

  std::vector<FilmImpulse> impulses(2);
  impulses[0].center = {0, 0, 1};
  impulses[0].radius = 0.1;
  impulses[0].acceleration = 3.0;  // zero direction: along −n
  impulses[0].start = 0.5;
  impulses[0].end = 1.0;
  impulses[1] = impulses[0];
  impulses[1].direction = {0, 2, 0};
  impulses[1].start = 2.0;
  impulses[1].end = 3.0;
  double b[9] = {};
  add_impulses(3, x, n, impulses, 0.4, b);  // before the window
  for (double v : b) EXPECT_EQ(v, 0.0);
  add_impulses(3, x, n, impulses, 0.5, b);  // start is inside
  EXPECT_EQ(b[2], -3.0);
  EXPECT_EQ(b[5], -3.0);
  EXPECT_EQ(b[8], 0.0);  // outside the radius
  double c[9] = {};
  add_impulses(3, x, n, impulses, 1.0, c);  // end is outside
  for (double v : c) EXPECT_EQ(v, 0.0);
  add_impulses(3, x, n, impulses, 2.5, c);
  EXPECT_EQ(c[1], 3.0);  // along the normalised direction
  EXPECT_EQ(c[2], 0.0);

  double d[3] = {};
  add_periodic_force(1, 2.0, 4.0, 0.5, d);  // α = π/4
  EXPECT_NEAR(d[0], 2.0 * std::cos(std::numbers::pi / 4), 1e-15);
  EXPECT_NEAR(d[1], 2.0 * (std::sin(std::numbers::pi / 4) + std::cos(std::numbers::pi / 2)), 1e-15);
  EXPECT_NEAR(d[2], 2.0, 1e-15);
}

}  // namespace
}  // namespace tfsph
