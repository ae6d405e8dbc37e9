// Small versions of the film validations (full size: tools/film_validation.sh, results and
// discussion in docs/validation/film_dynamics.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "validation_cases.hpp"

namespace tfsph::validation {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// A soft film: γ0 = 1 mN/m, 2h0 = 800 nm, so c = √(γ0/(ρh0)) = 1.6 m/s and the height
// pressure's sound speed is √(2α_h) c = 2.2 m/s at α_h = 1.
FlatFilmCase soft_flat_film() {
  FlatFilmCase c;
  c.params.gamma0 = 1e-3;
  c.params.gamma_a = 0.0;
  c.params.rest_half_thickness = 4e-7;
  c.params.alpha_h = 1.0;
  c.params.cfl = 0.1;
  c.fluid_side = 20;
  return c;
}

double min_column(const Series& s, size_t column) {
  double m = std::numeric_limits<double>::infinity();
  for (const Sample& r : s.rows) m = std::min(m, r.values[column]);
  return m;
}

// Validation 4: a flat film at rest in a fixed rim band stays at rest. On the hexagonal lattice:
// under the background pressure the square lattice is not a stable arrangement of SPH particles
// and rearranges, growing from round-off (docs/validation/film_dynamics.md).
TEST(FilmValidation, FlatFilmAtRestStaysAtRest) {
  FlatFilmCase c = soft_flat_film();
  c.end_time = 0.05;
  const FlatFilmResult r = run_flat_film(c);
  std::printf("flat film at rest: %zu steps, max speed %.3g m/s (round-off bound %.3g m/s)\n", r.steps, r.max_speed,
              r.round_off_speed_bound);
  // Every force cancels by the lattice's symmetry; only round-off can move a particle, bounded
  // by the accumulated 64 eps of the pressure pair terms (validation_cases.cpp).
  EXPECT_LE(r.max_speed, r.round_off_speed_bound);
  EXPECT_LT(r.final_h_std, 1e-12);
}

// Validation 4 and the "−1" of eq. (20) (decisions.md item 2): from a jittered start the
// background pressure (no −1) evens the particles out; with the −1, half the particles are under
// tension and pairs clump (the tensile instability of SPH).
TEST(FilmValidation, HeightPressureWithoutOffsetKeepsTheDistributionEven) {
  FlatFilmCase c = soft_flat_film();
  c.fluid_side = 16;
  c.hexagonal = false;  // a jittered square lattice: an uneven start
  c.jitter = 0.25;
  c.params.cfl = 0.25;
  c.end_time = 0.3;
  const FlatFilmResult even = run_flat_film(c);
  c.params.height_pressure_offset = true;
  const FlatFilmResult offset = run_flat_film(c);
  std::printf("jittered flat film, h std / closest pair: no offset %.4f -> %.4f, %.3f dx; with offset %.4f -> %.4f, "
              "%.3f dx\n", even.initial_h_std, even.final_h_std, even.min_distance, offset.initial_h_std,
              offset.final_h_std, offset.min_distance);
  EXPECT_LT(even.final_h_std, 0.7 * even.initial_h_std);
  EXPECT_GT(even.min_distance, 0.3);  // the jitter alone allows 0.5 Δx
  EXPECT_LT(offset.min_distance, 0.15);
  // Speeds stay acoustic: u ≈ c_s δh/h with δh/h <= 0.2 here, focusing allowing 2×.
  EXPECT_LT(even.max_speed, 2.0 * even.sound_speed * 0.2);
}

// Validation 4: a Gaussian thickness bump spreads and decays (the sign of the pressure force).
TEST(FilmValidation, ThicknessBumpSpreads) {
  FlatFilmCase c = soft_flat_film();
  c.fluid_side = 30;
  c.bump_amplitude = 0.2;
  c.bump_width = 0.05;
  c.end_time = 0.06;
  c.sample_every = 5;
  const FlatFilmResult r = run_flat_film(c);
  const double lowest = min_column(r.series, 2), highest = r.series.column_max("bump_peak_rel");
  std::printf("thickness bump: peak %.4f, lowest %.4f, highest %.4f (reflections from the rim come back)\n",
              r.initial_peak, lowest, highest);
  EXPECT_GT(r.initial_peak, 0.15);
  EXPECT_LT(lowest, 0.5 * r.initial_peak);           // it spreads within σ/c_s ≈ 0.02 s
  EXPECT_LE(highest, r.initial_peak * (1.0 + 1e-9));  // and never grows
  EXPECT_GT(r.min_distance, 0.3);
}

// Validation 5: momentum on a free flat film (no rim) is conserved to round-off by the pressure
// and viscous forces.
TEST(FilmValidation, FreeFlatFilmConservesMomentum) {
  FlatFilmCase c = soft_flat_film();
  c.rim = false;
  c.jitter = 0.3;
  c.params.viscosity = 0.01;
  c.end_time = 0.05;
  const FlatFilmResult r = run_flat_film(c);
  std::printf("free flat film: %zu steps, |Σ m u| %.3g kg m/s of Σ m|u| %.3g\n", r.steps, r.momentum_drift,
              r.momentum_scale);
  EXPECT_GT(r.momentum_scale, 0.0);
  // Each step adds at most ~64 eps of the momentum flux (pair sums of ~50 terms).
  EXPECT_LE(r.momentum_drift, static_cast<double>(r.steps) * 64 * kEps * r.momentum_scale);
}

// Validation 2: capillary wave on a bubble (Fig. 18), front speed within 5% of √(γ/(ρh)).
TEST(FilmValidation, CapillaryWaveOnABubble) {
  CapillaryWaveCase c;
  c.params.gamma0 = 1.1e-5;
  c.params.gamma_a = 0.0;
  c.params.rest_half_thickness = 4e-7;
  c.params.viscosity = 0.0;
  c.params.cfl = 0.2;
  c.particles = 2000;
  c.end_time = 12.5;  // the pulse's peak passes 1.6 m at about 11 s
  c.fit_from = 0.5;
  c.fit_to = 1.6;
  const CapillaryWaveResult r = run_capillary_wave(c);
  std::printf("capillary wave: expected %.4f m/s, fitted %.4f m/s (%+.2f%%, R² %.4f, %zu points), %zu steps\n",
              r.expected_speed, r.fitted_speed, 100 * (r.fitted_speed / r.expected_speed - 1), r.fit_r2, r.fit_points,
              r.steps);
  EXPECT_NEAR(r.expected_speed, 0.1658, 5e-5);
  EXPECT_NEAR(r.fitted_speed, r.expected_speed, 0.05 * r.expected_speed);
  EXPECT_GT(r.fit_r2, 0.99);
  EXPECT_GE(r.fit_points, 10u);
  EXPECT_LT(r.max_radius_error, 0.01);
}

// Validation 5: a closed bubble at rest keeps its radius within 1%.
TEST(FilmValidation, ClosedBubbleKeepsItsRadius) {
  BubbleRestCase c;
  c.params.gamma0 = 1.1e-5;
  c.params.gamma_a = 0.0;
  c.params.rest_half_thickness = 4e-7;
  c.params.cfl = 0.2;
  c.particles = 2000;
  c.end_time = 3.0;
  const BubbleRestResult r = run_bubble_rest(c);
  std::printf("bubble at rest: %zu steps, max |R/R0 − 1| %.3e, max speed %.3g m/s\n", r.steps, r.max_radius_error,
              r.max_speed);
  EXPECT_LT(r.max_radius_error, 0.01);
  // The discretised sphere settles: h varies by ~1% (h std), driving tangential flow of at most
  // c_s × 0.01 × focusing, c_s = √(2γ/(ρh0)) = 0.23 m/s.
  EXPECT_LT(r.max_speed, 0.23 * 0.1);
}

// Validation 3: numerical vs advected height on a disk with centripetal flow (Fig. 19).
TEST(FilmValidation, AdvectedHeightFollowsNumericalHeight) {
  HeightCase c;
  c.params.gamma0 = 1e-4;
  c.params.gamma_a = 0.0;
  c.params.rest_half_thickness = 4e-7;
  c.params.alpha_h = 0.1;
  c.params.cfl = 0.2;
  c.spacing = 0.0125;
  c.frames = 10;
  const HeightResult r = run_height_comparison(c);
  std::printf("height comparison: %zu particles, %zu steps, max over frames of mean |h − ĥ|/h = %.4f\n", r.particles,
              r.steps, r.max_mean_rel_diff);
  EXPECT_LT(r.max_mean_rel_diff, 0.05);
  EXPECT_GT(r.series.column_max("max_speed_m_s"), 0.02);  // the flow did run
}

}  // namespace
}  // namespace tfsph::validation
