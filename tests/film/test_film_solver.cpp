// The solver's life cycle on the serial harness: setup, passes, time step, diagnostics, errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.hpp"
#include "film/film_solver.hpp"
#include "film/time_step.hpp"
#include "geometry/vec3.hpp"
#include "film_test_support.hpp"

namespace tfsph {
namespace {

using testing::make_context;

FilmParams bubble_params() {
  FilmParams p;
  p.gamma0 = 1e-3;
  p.gamma_a = 0.0;
  p.rest_half_thickness = 4e-7;
  p.viscosity = 0.0;
  p.alpha_h = 0.1;
  p.closed_bubble = true;
  return p;
}

TEST(FilmSolver, SetupOnAClosedBubble) {
  FilmSolver solver(bubble_params());
  const double R = 0.5, h0 = 4e-7;
  testing::Layout layout = testing::fibonacci_sphere(2000, R);
  auto context = make_context(solver, layout, h0, 0.0);
  solver.setup(*context, {layout.spacing, {}, {0, 0, 1}});
  ParticleSet& ps = context->particles(Species::kFilm);
  const FilmFields& f = solver.fields();
  double h_err = 0.0;
  for (size_t i = 0; i < ps.n_owned(); ++i) {
    const double* x = &ps.data(f.position)[3 * i];
    const double* n = &ps.data(f.normal)[3 * i];
    EXPECT_GT(vec3::dot(x, n), 0.99 * R) << "normals are outward and close to radial";
    h_err = std::max(h_err, std::fabs(ps.data(f.h)[i] / h0 - 1.0));
    EXPECT_EQ(ps.data(f.h_adv)[i], ps.data(f.h)[i]);
    EXPECT_DOUBLE_EQ(ps.data(f.mass)[i], 1000.0 * ps.data(f.half_volume)[i]);
  }
  // h = Σ V W on a Fibonacci sphere with V = h0 A: the kernel's sampling error, a few percent.
  EXPECT_LT(h_err, 0.05);
  ASSERT_EQ(solver.bubbles().size(), 1u);
  const BubbleGas& gas = solver.bubbles()[0];
  EXPECT_NEAR(gas.equivalent_radius(), R, 0.01 * R);  // pyramid sum with numerical areas
  EXPECT_NEAR(gas.pressure_jump(), 4e-3 / gas.equivalent_radius(), 1e-12);
  EXPECT_NEAR(gas.ambient_pressure, 10 * gas.pressure_jump(), 1e-9);
  const FilmTimeStepLimits limits = solver.time_step_limits(*context);
  EXPECT_GT(limits.dt(), 0.0);
  std::printf("bubble time step %.3g s bound by %s (capillary %.3g, breathing %.3g)\n", limits.dt(), limits.binding(),
              limits.capillary, limits.breathing);
  const FilmDiagnostics d = solver.diagnostics(*context);
  EXPECT_EQ(d.particles, 2000.0);
  EXPECT_NEAR(d.film_volume, 2.0 * h0 * 4 * std::numbers::pi * R * R, 1e-12 * d.film_volume);
  EXPECT_EQ(d.max_speed, 0.0);
}

TEST(FilmSolver, NormalsWithoutAGuessAreOrientedFromTheScene) {
  FilmSolver solver(bubble_params());
  testing::Layout sphere = testing::fibonacci_sphere(1500, 1.0, {0.3, 0.2, -0.1});
  for (double& v : sphere.normal) v = 0.0;
  auto context = make_context(solver, sphere, 4e-7, 0.0);
  solver.setup(*context, {sphere.spacing, {}, {0, 0, 1}});  // centre from the particles' centroid
  ParticleSet& ps = context->particles(Species::kFilm);
  for (size_t i = 0; i < ps.n_owned(); ++i) {
    double d[3];
    vec3::sub(&ps.data(solver.fields().position)[3 * i], std::array<double, 3>{0.3, 0.2, -0.1}.data(), d);
    EXPECT_GT(vec3::dot(d, &ps.data(solver.fields().normal)[3 * i]), 0.98);
  }
  FilmParams open = bubble_params();
  open.closed_bubble = false;
  FilmSolver flat_solver(open);
  testing::Layout patch = testing::square_patch(20, 0.01);
  for (double& v : patch.normal) v = 0.0;
  auto flat = make_context(flat_solver, patch, 4e-7);
  flat_solver.setup(*flat, {0.01, {}, {0, 0, -1}});
  ParticleSet& fs = flat->particles(Species::kFilm);
  for (size_t i = 0; i < fs.n_owned(); ++i) EXPECT_EQ(fs.data(flat_solver.fields().normal)[3 * i + 2], -1.0);
}

TEST(FilmSolver, VortexSeedingIsDeterministicAndCompact) {
  FilmParams p = bubble_params();
  p.closed_bubble = false;
  p.vortex_count = 4;
  p.vortex_strength = 3.0;
  p.vortex_radius = 0.03;
  auto seeded = [&](std::uint64_t seed) {
    p.seed = seed;
    FilmSolver solver(p);
    testing::Layout patch = testing::square_patch(30, 0.01);
    auto context = make_context(solver, patch, 4e-7);
    solver.setup(*context, {0.01, {}, {0, 0, 1}});
    ParticleSet& ps = context->particles(Species::kFilm);
    const double* zeta = ps.data(solver.fields().vorticity);
    return std::vector<double>(zeta, zeta + ps.n_owned());
  };
  const std::vector<double> a = seeded(1), b = seeded(1), c = seeded(2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  size_t touched = 0;
  double largest = 0.0;
  for (double z : a) {
    touched += z != 0.0;
    largest = std::max(largest, std::fabs(z));
  }
  // Four disks of radius 3Δx hold at most 4 × π 9 ≈ 113 particles; overlaps may add up.
  EXPECT_GT(touched, 10u);
  EXPECT_LE(touched, 4u * 29u);
  EXPECT_LE(largest, 4 * 3.0);
  EXPECT_GT(largest, 0.0);
}

TEST(FilmSolver, BadScenesGiveClearErrors) {
  FilmSolver solver(bubble_params());
  testing::Layout sphere = testing::fibonacci_sphere(500, 1.0);
  {
    auto context = make_context(solver, sphere, 4e-7, 0.0);
    context->particles(Species::kFilm).data(solver.fields().half_volume)[17] = 0.0;
    try {
      solver.setup(*context, {sphere.spacing, {}, {0, 0, 1}});
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("id 17"), std::string::npos) << e.what();
    }
  }
  {
    auto context = make_context(solver, sphere, 4e-7, -1.0);  // closed_bubble but no bubble
    EXPECT_THROW(solver.setup(*context, {sphere.spacing, {}, {0, 0, 1}}), Error);
  }
  {
    auto context = make_context(solver, sphere, 4e-7, 0.0);
    EXPECT_THROW(solver.setup(*context, {0.0, {}, {0, 0, 1}}), Error);  // no spacing
  }
}

// The diagnostics columns of the bubbles after a restart (a resumed run appends to the file it
// wrote, so the header must come back the same, also after a puncture removed the bubbles).
TEST(FilmSolver, BubbleColumnsComeBackFromTheCheckpoint) {
  PhysicsState saved;
  saved.scalars["film.bubble_columns"] = 1.0;
  EXPECT_EQ(bubble_columns_from_checkpoint(saved, true, true, 0), 1u);   // punctured: no bubble, its columns
  EXPECT_EQ(bubble_columns_from_checkpoint(saved, false, true, 1), 1u);  // closed
  // Written before the key: the bubbles held, or after a puncture the one bubble a scene names.
  const PhysicsState old;
  EXPECT_EQ(bubble_columns_from_checkpoint(old, false, true, 1), 1u);
  EXPECT_EQ(bubble_columns_from_checkpoint(old, true, true, 0), 1u);
  EXPECT_EQ(bubble_columns_from_checkpoint(old, false, false, 0), 0u);  // an open film
  // A damaged value names the key instead of a loop over 2^64 columns or a short row later.
  for (double bad : {std::nan(""), -1.0, 0.5, 2e6}) {
    PhysicsState damaged;
    damaged.scalars["film.bubble_columns"] = bad;
    try {
      bubble_columns_from_checkpoint(damaged, true, true, 0);
      ADD_FAILURE() << "no error for " << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("film.bubble_columns"), std::string::npos) << e.what();
    }
  }
  saved.scalars["film.bubble_columns"] = 0.0;  // fewer columns than bubbles held
  EXPECT_THROW(bubble_columns_from_checkpoint(saved, false, true, 1), Error);
}

TEST(FilmSolver, TooFastParticlesStopTheRunWithTheirIds) {
  FilmParams p = bubble_params();
  p.closed_bubble = false;
  p.max_speed = 1.0;
  FilmSolver solver(p);
  testing::Layout patch = testing::square_patch(12, 0.01);
  auto context = make_context(solver, patch, 4e-7);
  solver.setup(*context, {0.01, {}, {0, 0, 1}});
  ParticleSet& ps = context->particles(Species::kFilm);
  ps.data(solver.fields().velocity)[3 * 5 + 1] = 2.0;
  try {
    solver.advance(*context, 1e-4, 0.0, 0);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("1 film particle(s)"), std::string::npos) << m;
    EXPECT_NE(m.find("id 5 "), std::string::npos) << m;
    EXPECT_NE(m.find("run.max_speed"), std::string::npos) << m;
  }
  // A NaN velocity counts as too fast; at most max_listed particles are listed.
  const std::uint64_t ids[3] = {4, 8, 15};
  const double x[9] = {}, u[9] = {0.5, 0, 0, std::nan(""), 0, 0, 3, 0, 0};
  const std::string m = describe_fast_particles(3, ids, x, u, 1.0, 1);
  EXPECT_NE(m.find("2 film particle(s)"), std::string::npos) << m;
  EXPECT_NE(m.find("id 8 "), std::string::npos) << m;
  EXPECT_EQ(m.find("id 15 "), std::string::npos) << m;
  EXPECT_EQ(describe_fast_particles(1, ids, x, u, 1.0), "");
}

TEST(FilmSolver, StepPassesNameTheirNeighbourReads) {
  FilmParams p = bubble_params();
  FilmSolver solver(p);
  FieldRegistry registry;
  solver.declare_fields(registry);
  const std::vector<Pass> passes = solver.step_passes(1e-3, 0.0, 0);
  std::vector<std::string> names;
  for (const Pass& pass : passes) names.push_back(pass.name);
  // No bubble state yet (setup not run), no diffusion: the gas pass is absent.
  const std::vector<std::string> expected = {"FilmPreliminaries", "FilmAdvectedHeight", "FilmForces",
                                             "FilmIntegrate",     "FilmFrames",         "FilmHeight"};
  EXPECT_EQ(names, expected);
  const FilmFields& f = solver.fields();
  EXPECT_NE(std::find(passes[2].reads.begin(), passes[2].reads.end(), f.pressure), passes[2].reads.end());
  EXPECT_EQ(passes[3].reads.size(), 0u);
}

TEST(FilmSolver, TimeStepLimits) {
  FilmParams p;
  p.cfl = 0.2;
  p.gamma0 = 0.05;
  p.rest_half_thickness = 5e-7;
  p.alpha_h = 2.0;
  p.alpha_k = 1.0;
  p.alpha_d = 1.0;
  p.viscosity = 1e-3;
  p.surfactant_diffusivity = 1e-3;
  FilmTimeStepInput in;
  in.spacing = 0.01;
  in.max_speed = 2.0;
  in.min_h = 4e-7;
  in.max_h = 6e-7;
  in.max_gamma = 0.05;
  in.laplacian_stiffness = 1e4;
  in.breathing_frequency = 3.0;
  const FilmTimeStepLimits l = film_time_step_limits(p, in);
  EXPECT_DOUBLE_EQ(l.cfl, 0.2 * 0.01 / 2.0);
  const double c = std::sqrt(0.05 / (1000 * 4e-7));
  EXPECT_DOUBLE_EQ(l.capillary, std::min(0.2 * 0.01 / c, 1.0 / (c * std::sqrt(2e4))));
  const double cs = std::sqrt(2 * 2.0 * 0.05 * 6e-7 / (1000 * 25e-14));
  EXPECT_DOUBLE_EQ(l.sound, std::min(0.2 * 0.01 / cs, 1.0 / (cs * std::sqrt(2e4))));
  EXPECT_DOUBLE_EQ(l.viscous, 1.0 / (2e4 * 1e-3 * 3 / 1000));
  EXPECT_DOUBLE_EQ(l.diffusion, 1.0 / (2e4 * 1e-3));
  EXPECT_DOUBLE_EQ(l.breathing, 0.05);
  EXPECT_EQ(l.dt(), std::min({l.cfl, l.capillary, l.sound, l.thickness_wave, l.viscous, l.diffusion, l.breathing}));
  EXPECT_STREQ(l.binding(), "height pressure");
  p.tangential_terms = false;
  EXPECT_TRUE(std::isinf(film_time_step_limits(p, in).sound));
  in.max_speed = 0.0;
  EXPECT_TRUE(std::isinf(film_time_step_limits(p, in).cfl));
}

// A restart from the checkpointed fields and save_state() continues bit for bit.
TEST(FilmSolver, RestartContinuesBitwise) {
  FilmParams p = bubble_params();
  p.gamma_a = 5e-4;
  p.viscosity = 0.02;
  p.surfactant_diffusivity = 1e-4;
  p.vortex_count = 3;
  p.vortex_strength = 1.0;
  p.vortex_radius = 0.2;
  p.vorticity_confinement = 0.3;
  FilmImpulse push;
  push.center = {0, 0, 0.5};
  push.radius = 0.2;
  push.acceleration = 1.0;
  push.end = 1.0;
  p.impulses = {push};
  testing::Layout layout = testing::fibonacci_sphere(600, 0.5);
  FilmSolver first(p);
  auto context = make_context(first, layout, 4e-7, 0.0);
  ParticleSet& ps = context->particles(Species::kFilm);
  for (size_t i = 0; i < ps.n_owned(); ++i) ps.data(first.fields().surfactant)[i] = ps.data(first.fields().position)[3 * i] > 0 ? 1 : 0;
  first.setup(*context, {layout.spacing, {}, {0, 0, 1}});
  double t = 0.0;
  std::uint64_t step = 0;
  auto run = [&](FilmSolver& solver, StepContext& c, int steps) {
    for (int k = 0; k < steps; ++k, ++step) {
      const double dt = solver.stable_dt(c);
      solver.advance(c, dt, t, step);
      t += dt;
    }
  };
  run(first, *context, 5);
  (void)first.diagnostics(*context);  // must not change what follows
  // Checkpoint: the kCheckpointed fields, the ids and the solver's own state.
  const FieldRegistry& registry = ps.fields();
  ParticleSet saved(Species::kFilm, registry);
  saved.resize_owned(ps.n_owned());
  for (size_t i = 0; i < ps.n_owned(); ++i) saved.ids()[i] = ps.ids()[i];
  for (FieldId f : registry.with(kCheckpointed)) std::copy(ps.field(f).begin(), ps.field(f).end(), saved.field(f).begin());
  PhysicsState state;
  first.save_state(state);
  const double t_saved = t;
  const std::uint64_t step_saved = step;
  run(first, *context, 6);

  FilmSolver second(p);
  FieldRegistry fresh;
  second.declare_fields(fresh);
  testing::SerialFilmContext restarted(std::move(saved), p.kernel_radius * layout.spacing);
  second.load_state(restarted, state);
  t = t_saved;
  step = step_saved;
  run(second, restarted, 6);
  const ParticleSet& a = context->particles(Species::kFilm);
  const ParticleSet& b = restarted.particles(Species::kFilm);
  for (FieldId f : registry.with(kCheckpointed)) {
    EXPECT_TRUE(std::equal(a.field(f).begin(), a.field(f).end(), b.field(f).begin())) << registry.spec(f).name;
  }
  EXPECT_TRUE(std::equal(a.field(first.fields().h).begin(), a.field(first.fields().h).end(),
                         b.field(second.fields().h).begin()));
  EXPECT_EQ(first.bubbles()[0].gas_constant, second.bubbles()[0].gas_constant);
  const std::vector<std::string> columns = second.diagnostic_columns();
  EXPECT_EQ(columns.size(), second.diagnostic_row(second.diagnostics(restarted)).size());
  EXPECT_EQ(columns.back(), "bubble0_pressure_Pa");
}

}  // namespace
}  // namespace tfsph
