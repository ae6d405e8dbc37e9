// Rank-count independence (decisions.md item 12): the film solver run on the parallel engine at
// 1, 2 and 3 ranks gives bitwise the same particle state as the serial harness, here with every
// term switched on (tangential pressure, Marangoni, viscosity, vorticity confinement and
// diffusion, surfactant diffusion, closed-bubble gas, an impulse and gravity). The engine run takes
// the run loop's order (FilmSolver::begin_step, stable_dt, advance) on most steps, the serial
// one never calls begin_step, so both paths must give the same bits; on one step the velocities
// change after begin_step, which must make stable_dt and advance compute the step start again.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

#include "core/random.hpp"
#include "engine/engine.hpp"
#include "film/film_solver.hpp"
#include "film_test_support.hpp"

namespace tfsph {
namespace {

FilmParams busy_params() {
  FilmParams p;
  p.gamma0 = 1e-4;
  p.gamma_a = 5e-5;
  p.rest_half_thickness = 4e-7;
  p.viscosity = 0.05;
  p.alpha_h = 0.5;
  p.surfactant_diffusivity = 1e-4;
  p.vorticity_diffusivity = 1e-4;
  p.vorticity_confinement = 0.5;
  p.vortex_count = 5;
  p.vortex_strength = 2.0;
  p.vortex_radius = 0.15;
  p.gravity = {0.0, 0.0, -0.01};
  p.closed_bubble = true;
  p.cfl = 0.3;
  FilmImpulse push;
  push.center = {0.0, 0.0, 0.5};
  push.radius = 0.2;
  push.acceleration = 2.0;
  push.end = 0.5;
  p.impulses = {push};
  return p;
}

// A jittered bubble with a surfactant spot, the same for every rank count.
testing::Layout bubble_layout() {
  testing::Layout layout = testing::fibonacci_sphere(800, 0.5);
  const CounterRandom random(9);
  for (size_t i = 0; i < layout.size(); ++i)
    for (int k = 0; k < 3; ++k) layout.x[3 * i + k] += 0.1 * layout.spacing * (random.uniform(i, 0, RandomStream::kTest, k) - 0.5);
  return layout;
}

void fill_surfactant(ParticleSet& ps, const FilmFields& f) {
  for (size_t i = 0; i < ps.n_owned(); ++i)
    ps.data(f.surfactant)[i] = ps.data(f.position)[3 * i] > 0.2 ? 0.5 : 0.0;
}

constexpr int kSteps = 30;
constexpr int kPerturbedStep = 12;

// A change of state between begin_step and advance (the velocities, so ∇_s·u and p change).
void perturb_velocities(ParticleSet& ps, const FilmFields& f) {
  for (size_t i = 0; i < 3 * ps.n_owned(); ++i) ps.data(f.velocity)[i] *= 1.01;
}

TEST(FilmRanks, EngineRunMatchesTheSerialRunBitwise) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const testing::Layout layout = bubble_layout();

  // Serial reference (every rank computes it).
  FilmSolver serial(busy_params());
  auto context = testing::make_context(serial, layout, 4e-7, 0.0);
  fill_surfactant(context->particles(Species::kFilm), serial.fields());
  serial.setup(*context, {layout.spacing, {}, {0, 0, 1}});
  double t = 0.0;
  std::vector<double> dts;
  for (int step = 0; step < kSteps; ++step) {
    if (step == kPerturbedStep) perturb_velocities(context->particles(Species::kFilm), serial.fields());
    const double dt = serial.stable_dt(*context);
    serial.advance(*context, dt, t, static_cast<std::uint64_t>(step));
    t += dt;
    dts.push_back(dt);
  }

  // The same on the engine; every rank starts with a round-robin share.
  FilmSolver parallel(busy_params());
  FieldRegistry registry;
  const FilmFields f = parallel.declare_fields(registry);
  Engine engine(MPI_COMM_WORLD, EngineSettings{});
  engine.add_species(Species::kFilm, registry, parallel.params().kernel_radius * layout.spacing);
  {
    ParticleSet seed = testing::make_film_particles(parallel, layout, 4e-7, 0.0);
    ParticleSet& ps = engine.particles(Species::kFilm);
    for (size_t id = static_cast<size_t>(rank); id < seed.n_owned(); id += static_cast<size_t>(size)) {
      const size_t i = ps.add_owned(id);
      for (int fid = 0; fid < registry.size(); ++fid) {
        const int c = registry.spec(fid).components;
        for (int k = 0; k < c; ++k) ps.data(fid)[c * i + k] = seed.data(fid)[c * id + k];
      }
    }
    fill_surfactant(ps, f);
  }
  engine.distribute();
  parallel.setup(engine, {layout.spacing, {}, {0, 0, 1}});
  t = 0.0;
  for (int step = 0; step < kSteps; ++step) {
    engine.set_step(static_cast<std::uint64_t>(step));
    if (step % 5 != 4) parallel.begin_step(engine, t);  // every fifth step without, as a test harness would
    if (step == kPerturbedStep) {
      perturb_velocities(engine.particles(Species::kFilm), f);
      engine.mark_written(Species::kFilm, std::span<const FieldId>(&f.velocity, 1));
    }
    const double dt = parallel.stable_dt(engine);
    EXPECT_EQ(dt, dts[static_cast<size_t>(step)]) << "step " << step;
    parallel.advance(engine, dt, t, static_cast<std::uint64_t>(step));
    t += dt;
  }

  // Compare every owned particle's state with the serial one, bit for bit.
  const ParticleSet& reference = context->particles(Species::kFilm);
  const ParticleSet& ps = engine.particles(Species::kFilm);
  const FieldId compared[] = {f.position, f.velocity, f.normal, f.h, f.h_adv, f.surfactant, f.vorticity, f.pressure};
  size_t mismatches = 0;
  for (size_t i = 0; i < ps.n_owned(); ++i) {
    const std::uint64_t id = ps.ids()[i];
    for (FieldId fid : compared) {
      const int c = registry.spec(fid).components;
      if (std::memcmp(&ps.data(fid)[c * i], &reference.data(fid)[c * id], sizeof(double) * static_cast<size_t>(c)) != 0)
        if (mismatches++ < 5)
          ADD_FAILURE() << "rank " << rank << ": particle " << id << " field " << registry.spec(fid).name << " differs: "
                        << ps.data(fid)[c * i] << " vs " << reference.data(fid)[c * id];
    }
  }
  EXPECT_EQ(mismatches, 0u);
  const FilmDiagnostics a = serial.diagnostics(*context), b = parallel.diagnostics(engine);
  EXPECT_EQ(a.particles, b.particles);
  EXPECT_EQ(a.kinetic_energy, b.kinetic_energy);
  EXPECT_EQ(a.momentum[2], b.momentum[2]);
  EXPECT_EQ(a.bubbles[0].volume, b.bubbles[0].volume);
  EXPECT_GT(a.max_speed, 0.0);
  if (rank == 0)
    std::printf("%d ranks: %d steps to t = %.3g s, max speed %.3g m/s, %zu ghosts on rank 0, %llu neighbour builds\n", size,
                kSteps, t, a.max_speed, ps.n_ghost(), static_cast<unsigned long long>(engine.statistics().neighbor_builds));
}

}  // namespace
}  // namespace tfsph
