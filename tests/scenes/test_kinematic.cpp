// 500 steps of the kinematic scene: every particle is where the exact motion puts it, and
// every id is still there exactly once, while particles keep changing owner.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/time_driver.hpp"
#include "engine/engine.hpp"
#include "parallel/migration.hpp"
#include "scenes/kinematic.hpp"

using namespace tfsph;

namespace {

std::vector<std::uint64_t> all_ids(const ParticleSet& p) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<std::uint64_t> mine(p.ids().begin(), p.ids().begin() + static_cast<long>(p.n_owned()));
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<size_t>(size)), displs(static_cast<size_t>(size));
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::partial_sum(counts.begin(), counts.end() - 1, displs.begin() + 1);
  std::vector<std::uint64_t> all(static_cast<size_t>(displs.back() + counts.back()));
  MPI_Allgatherv(mine.data(), count, MPI_UINT64_T, all.data(), counts.data(), displs.data(), MPI_UINT64_T, MPI_COMM_WORLD);
  std::sort(all.begin(), all.end());
  return all;
}

}  // namespace

TEST(KinematicScene, FiveHundredStepsFollowTheExactMotion) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  KinematicParams p;
  p.film_particles = 4000;
  p.bulk_particles = 4000;
  p.radius = 1.0;
  p.centre = {0.1, -0.2, 0.05};
  p.angular_velocity = {0.3, 0.2, 1.0};
  p.film_field = KinematicField::kRotation;
  p.bulk_field = KinematicField::kSwirl;
  p.swirl_period = 2.0;
  p.support_radius = 0.12;
  p.cfl = 0.5;  // large steps: particles cross the cuts often within 500 steps
  EngineSettings settings;
  settings.rebalance_check_interval = 100;
  Engine engine(MPI_COMM_WORLD, settings);
  KinematicPhysics physics(p);
  for (Species s : {Species::kFilm, Species::kBulk}) {
    FieldRegistry registry;
    physics.declare_fields(s, registry);
    engine.add_species(s, std::move(registry), physics.support_radius(s));
  }
  physics.create_particles(engine, rank, size);
  engine.distribute();
  physics.initialize(engine, false);

  TimeDriver driver(0.05, 100.0);
  double time = 0;
  std::int64_t next_frame = 1;
  for (std::uint64_t step = 0; step < 500; ++step) {
    engine.set_step(step);
    const double dt = driver.step_size(time, physics.stable_dt(engine), next_frame);
    physics.advance(engine, time, dt, step);
    bool frame = false;
    time = driver.advance(time, dt, next_frame, frame);
    if (frame) ++next_frame;
  }
  EXPECT_GT(time, 1.0);  // several swirl periods' worth of motion on the outside
  // 1e-12 relative: 500 rotations by Rodrigues' formula each add a few ulp (~1e-16) of error.
  for (Species s : {Species::kFilm, Species::kBulk}) {
    const ParticleSet& particles = engine.particles(s);
    const FieldId x = particles.fields().require("position");
    double worst = 0;
    for (size_t i = 0; i < particles.n_owned(); ++i) {
      const auto x0 = kinematic_initial_position(p, s, particles.ids()[i]);
      const auto exact = kinematic_position(p, s, x0, time);
      double err2 = 0, norm2 = 0;
      for (int k = 0; k < 3; ++k) {
        err2 += std::pow(particles.data(x)[3 * i + k] - exact[static_cast<size_t>(k)], 2);
        norm2 += exact[static_cast<size_t>(k)] * exact[static_cast<size_t>(k)];
      }
      worst = std::max(worst, std::sqrt(err2 / norm2));
    }
    worst = engine.max(worst);
    EXPECT_LT(worst, 1e-12) << species_name(s);
    auto ids = all_ids(particles);
    const std::uint64_t n = s == Species::kFilm ? p.film_particles : p.bulk_particles;
    ASSERT_EQ(ids.size(), n);
    for (std::uint64_t id = 0; id < n; ++id) {
      ASSERT_EQ(ids[id], id);
    }
  }
  if (size > 1) {
    EXPECT_GT(engine.statistics().particles_migrated, 0u);
  }
  EXPECT_GT(engine.statistics().neighbor_builds, 10u);
}
