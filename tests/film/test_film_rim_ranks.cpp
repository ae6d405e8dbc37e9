// Rank-count independence with rims and reseeding (decisions.md item 12): a disk in a moving
// circular rim under gravity, pulled away from the rim so that particles are reseeded, run on the
// parallel engine at 1, 2 and 3 ranks, gives bitwise the serial harness's state (matched by id,
// since reseeded ids are (1<<63) | (step<<28) | rim id). The engine run calls begin_step before
// stable_dt as the run loop does, the serial one does not: the two paths give the same bits with
// moving walls (φ at the step's time) and reseeding (particles added at the end of a step).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <map>

#include "engine/engine.hpp"
#include "film/film_solver.hpp"
#include "rim_layouts.hpp"

namespace tfsph {
namespace {

constexpr double kDx = 0.01, kH0 = 4e-7;
constexpr int kSteps = 40, kRimRing = 9;

FilmParams rim_params() {
  FilmParams p;
  p.gamma0 = 1e-3;
  p.gamma_a = 0.0;
  p.rest_half_thickness = kH0;
  p.viscosity = 0.01;
  p.gravity = {0.0, -2.0, 0.0};
  p.cfl = 0.2;
  p.solids = {testing::ring_solid(kRimRing * kDx)};
  p.solids[0].velocity = {0.0, 0.05, 0.0};  // the rim moves too
  p.reseeding.enabled = true;
  p.reseeding.interval = 0.0;
  p.reseeding.threshold = 1.2;
  p.reseeding.probability = 0.7;
  return p;
}

void push_fluid(ParticleSet& ps, const FilmFields& f) {
  for (size_t i = 0; i < ps.n_owned(); ++i)
    if (ps.data(f.boundary)[i] == 0.0) ps.data(f.velocity)[3 * i + 1] = -0.5;
}

TEST(FilmRimRanks, ReseedingRunMatchesTheSerialRunBitwise) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const testing::RingDisk disk = testing::ring_disk(kRimRing, kRimRing, kDx);

  FilmSolver serial(rim_params());
  testing::SerialFilmContext context(testing::ring_disk_particles(serial, disk, kH0), 4 * kDx);
  push_fluid(context.particles(Species::kFilm), serial.fields());
  serial.setup(context, {kDx, {}, {0, 0, 1}});
  double t = 0.0;
  std::vector<double> dts;
  for (int step = 0; step < kSteps; ++step) {
    const double dt = serial.stable_dt(context);
    serial.advance(context, dt, t, static_cast<std::uint64_t>(step));
    t += dt;
    dts.push_back(dt);
  }

  FilmSolver parallel(rim_params());
  FieldRegistry registry;
  const FilmFields f = parallel.declare_fields(registry);
  Engine engine(MPI_COMM_WORLD, EngineSettings{});
  engine.add_species(Species::kFilm, registry, parallel.params().kernel_radius * kDx);
  {
    ParticleSet seed = testing::ring_disk_particles(parallel, disk, kH0);
    push_fluid(seed, f);
    ParticleSet& ps = engine.particles(Species::kFilm);
    for (size_t id = static_cast<size_t>(rank); id < seed.n_owned(); id += static_cast<size_t>(size)) {
      const size_t i = ps.add_owned(id);
      for (int fid = 0; fid < registry.size(); ++fid) {
        const int c = registry.spec(fid).components;
        for (int k = 0; k < c; ++k) ps.data(fid)[c * i + k] = seed.data(fid)[c * id + k];
      }
    }
  }
  engine.distribute();
  parallel.setup(engine, {kDx, {}, {0, 0, 1}});
  t = 0.0;
  for (int step = 0; step < kSteps; ++step) {
    engine.set_step(static_cast<std::uint64_t>(step));
    parallel.begin_step(engine, t);
    const double dt = parallel.stable_dt(engine);
    EXPECT_EQ(dt, dts[static_cast<size_t>(step)]) << "step " << step;
    parallel.advance(engine, dt, t, static_cast<std::uint64_t>(step));
    t += dt;
  }

  const ParticleSet& reference = context.particles(Species::kFilm);
  std::map<std::uint64_t, size_t> index_of;
  for (size_t i = 0; i < reference.n_owned(); ++i) index_of[reference.ids()[i]] = i;
  const ParticleSet& ps = engine.particles(Species::kFilm);
  const FieldId compared[] = {f.position, f.velocity, f.normal, f.h, f.h_adv, f.mass, f.half_volume, f.pressure,
                              f.boundary};
  size_t mismatches = 0;
  for (size_t i = 0; i < ps.n_owned(); ++i) {
    const std::uint64_t id = ps.ids()[i];
    const auto it = index_of.find(id);
    if (it == index_of.end()) {
      ADD_FAILURE() << "rank " << rank << ": particle " << id << " is not in the serial run";
      continue;
    }
    for (FieldId fid : compared) {
      const int c = registry.spec(fid).components;
      if (std::memcmp(&ps.data(fid)[c * i], &reference.data(fid)[c * it->second], sizeof(double) * static_cast<size_t>(c)) != 0)
        if (mismatches++ < 5)
          ADD_FAILURE() << "rank " << rank << ": particle " << id << " field " << registry.spec(fid).name << " differs";
    }
  }
  EXPECT_EQ(mismatches, 0u);
  const FilmDiagnostics a = serial.diagnostics(context), b = parallel.diagnostics(engine);
  EXPECT_EQ(a.particles, b.particles);
  EXPECT_EQ(a.reseeded_particles, b.reseeded_particles);
  EXPECT_EQ(a.reseeded_volume, b.reseeded_volume);
  EXPECT_EQ(a.kinetic_energy, b.kinetic_energy);
  EXPECT_GT(a.reseeded_particles, 0.0);  // the run must exercise reseeding
  if (rank == 0)
    std::printf("%d ranks: %d steps, %.0f particles (%.0f reseeded), max speed %.3g m/s\n", size, kSteps, a.particles,
                a.reseeded_particles, a.max_speed);
}

}  // namespace
}  // namespace tfsph
