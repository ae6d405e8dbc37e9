// Engine kernels: neighbour list build (film on a sphere, bulk in a box), ghost forward
// exchange and migration. MPI benchmarks use a fixed iteration count so every rank runs the
// same collectives; rank 0 reports.
#include <benchmark/benchmark.h>
#include <mpi.h>
#include <petscsys.h>

#include <cmath>

#include "core/random.hpp"
#include "engine/engine.hpp"
#include "neighbors/cell_list.hpp"

using namespace tfsph;

namespace {

// Film: even points on a sphere at spacing dx, list radius 4.5 dx (kernel 4 dx + skin).
// Bulk: a jittered lattice at spacing dx, list radius 2.5 dx (about 50 neighbours).
void make_points(bool film, size_t n, std::vector<double>& x, std::vector<std::uint64_t>& ids, double& radius) {
  x.resize(3 * n);
  ids.resize(n);
  CounterRandom random(3);
  if (film) {
    const double dx = std::sqrt(4 * M_PI / static_cast<double>(n));
    for (size_t i = 0; i < n; ++i) {
      double z = 1 - (2.0 * static_cast<double>(i) + 1) / static_cast<double>(n), rho = std::sqrt(1 - z * z);
      double phi = static_cast<double>(i) * M_PI * (3 - std::sqrt(5.0));
      x[3 * i] = rho * std::cos(phi), x[3 * i + 1] = rho * std::sin(phi), x[3 * i + 2] = z;
      ids[i] = i;
    }
    radius = 4.5 * dx;
  } else {
    const size_t side = static_cast<size_t>(std::cbrt(static_cast<double>(n))) + 1;
    const double dx = 1.0 / static_cast<double>(side);
    for (size_t i = 0; i < n; ++i) {
      size_t a = i % side, b = (i / side) % side, c = i / (side * side);
      x[3 * i] = dx * (static_cast<double>(a) + 0.3 * random.uniform(i, 0, RandomStream::kTest, 0));
      x[3 * i + 1] = dx * (static_cast<double>(b) + 0.3 * random.uniform(i, 0, RandomStream::kTest, 1));
      x[3 * i + 2] = dx * (static_cast<double>(c) + 0.3 * random.uniform(i, 0, RandomStream::kTest, 2));
      ids[i] = i;
    }
    radius = 2.5 * dx;
  }
}

void BM_NeighbourBuild(benchmark::State& state, bool film) {
  std::vector<double> x;
  std::vector<std::uint64_t> ids;
  double radius = 0;
  const size_t n = static_cast<size_t>(state.range(0));
  make_points(film, n, x, ids, radius);
  size_t pairs = 0;
  for (auto _ : state) {
    NeighborList list = build_neighbor_list(x, n, ids, radius);
    pairs = list.total();
    benchmark::DoNotOptimize(list.delta.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["neighbours_per_particle"] = static_cast<double>(pairs) / static_cast<double>(n);
  state.counters["time_per_particle"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_NeighbourBuild, film, true)->Arg(10000)->Arg(160000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NeighbourBuild, bulk, false)->Arg(10000)->Arg(160000)->Unit(benchmark::kMillisecond);

FieldRegistry bench_registry() {
  FieldRegistry r;
  r.declare({"position", 3, kStateField, "m", ""});
  r.declare({"velocity", 3, kStateField, "m/s", ""});
  r.declare({"h", 1, kStateField, "m", ""});
  r.declare({"scratch", 4, kGhosted, "1", ""});
  return r;
}

std::unique_ptr<Engine> distributed_film(size_t n) {
  auto engine = std::make_unique<Engine>(MPI_COMM_WORLD, EngineSettings{});
  std::vector<double> x;
  std::vector<std::uint64_t> ids;
  double radius = 0;
  make_points(true, n, x, ids, radius);
  engine->add_species(Species::kFilm, bench_registry(), radius / 1.25);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ParticleSet& p = engine->particles(Species::kFilm);
  for (size_t i = static_cast<size_t>(rank); i < n; i += static_cast<size_t>(size)) {
    size_t k = p.add_owned(ids[i]);
    std::copy(&x[3 * i], &x[3 * i + 3], p.data(0) + 3 * k);
  }
  engine->distribute();
  return engine;
}

// Forward exchange of 8 doubles per ghost (velocity, h, a 4-vector): bytes per second sent.
void BM_GhostForward(benchmark::State& state) {
  auto engine = distributed_film(static_cast<size_t>(state.range(0)));
  ParticleSet& p = engine->particles(Species::kFilm);
  const FieldId fields[] = {1, 2, 3};
  std::uint64_t before = engine->halo(Species::kFilm).bytes_forwarded();
  for (auto _ : state) {
    engine->mark_written(Species::kFilm, fields);
    engine->update_ghosts(Species::kFilm, fields);
  }
  std::uint64_t bytes = engine->halo(Species::kFilm).bytes_forwarded() - before;
  state.SetBytesProcessed(static_cast<int64_t>(bytes));
  state.counters["ghosts"] = static_cast<double>(p.n_ghost());
}
BENCHMARK(BM_GhostForward)->Arg(160000)->Iterations(200)->Unit(benchmark::kMicrosecond);

// Migration after every particle moved by 3 spacings along a great circle: particles per second.
void BM_Migration(benchmark::State& state) {
  auto engine = distributed_film(static_cast<size_t>(state.range(0)));
  ParticleSet& p = engine->particles(Species::kFilm);
  const double angle = 3 * std::sqrt(4 * M_PI / static_cast<double>(state.range(0)));
  std::uint64_t moved_before = engine->statistics().particles_migrated;
  for (auto _ : state) {
    double* x = p.data(0);
    const double c = std::cos(angle), s = std::sin(angle);
    for (size_t i = 0; i < p.n_owned(); ++i) {
      double a = x[3 * i], b = x[3 * i + 1];
      x[3 * i] = c * a - s * b, x[3 * i + 1] = s * a + c * b;
    }
    engine->positions_moved(Species::kFilm);  // beyond half the skin: migrate and rebuild
  }
  state.counters["migrated_per_rebuild"] =
      static_cast<double>(engine->statistics().particles_migrated - moved_before) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(p.n_owned()));
}
BENCHMARK(BM_Migration)->Arg(160000)->Iterations(20)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  PetscInitializeNoArguments();
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  benchmark::Initialize(&argc, argv);
  if (rank == 0) {
    benchmark::RunSpecifiedBenchmarks();
  } else {
    // Other ranks run the same benchmarks (same collectives) and report nothing.
    class Quiet : public benchmark::BenchmarkReporter {
     public:
      bool ReportContext(const Context&) override { return true; }
      void ReportRuns(const std::vector<Run>&) override {}
    } quiet;
    benchmark::RunSpecifiedBenchmarks(&quiet);
  }
  benchmark::Shutdown();
  PetscFinalize();
  return 0;
}
