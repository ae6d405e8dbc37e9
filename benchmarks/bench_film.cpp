// Film pass kernels on an evenly sampled sphere (the oscillating bubble's geometry), one rank:
// each benchmark is one pass over all particles, reported per particle. The lists hold the
// candidates within (1 + skin) H as the engine builds them, with the active prefix the engine
// adds (the candidates inside H first; TFSPH_FILM_PREFIX=0 in the environment leaves it out).
// TFSPH_FILM_SIMD=0 selects the scalar loops, so the variants can be compared in one binary
// (results are bitwise equal).
//   build/benchmarks/bench_film --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Arguments: particles, kernel radius in spacings.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <vector>

#include "core/random.hpp"
#include "film_pass_arrays.hpp"
#include "film/curvature.hpp"
#include "film/pressure.hpp"
#include "film/film_forces.hpp"
#include "film/film_operators.hpp"
#include "film/height.hpp"
#include "film/normals.hpp"
#include "film/transport.hpp"
#include "geometry/analytic_surfaces.hpp"
#include "neighbors/active_prefix.hpp"
#include "neighbors/cell_list.hpp"

using namespace tfsph;

namespace {

struct Film : FilmPassArrays {
  NeighborList scratch;  // a copy for BM_Partition to reorder
};

// One film per (particles, radius), kept between benchmarks.
const Film& film(size_t n, double radius_spacings) {
  static std::vector<std::pair<std::pair<size_t, double>, std::unique_ptr<Film>>> cache;
  for (auto& c : cache)
    if (c.first == std::make_pair(n, radius_spacings)) return *c.second;
  auto f = std::make_unique<Film>();
  const double centre[3] = {0.0, 0.0, 0.0};
  SurfacePoints s = sample_sphere_even(n, 0.5, centre);
  f->n = n;
  f->x = s.position;
  f->normal = s.normal;
  const double dx = s.mean_spacing();
  f->rule.support = radius_spacings * dx;
  CounterRandom random(7);
  // Positions jittered off the sphere by 1% of a spacing, as a running film is.
  for (size_t i = 0; i < 3 * n; ++i) f->x[i] += 0.01 * dx * (random.uniform(i, 0, RandomStream::kTest, 0) - 0.5);
  f->ids.resize(n);
  f->velocity.resize(3 * n);
  for (size_t i = 0; i < n; ++i) {
    f->ids[i] = i;
    for (int k = 0; k < 3; ++k) f->velocity[3 * i + k] = random.uniform(i, 0, RandomStream::kTest, 1 + k) - 0.5;
  }
  f->V.assign(n, 250e-9 * dx * dx);
  f->mass.assign(n, 1000.0 * 250e-9 * dx * dx);
  f->pressure.resize(n);
  f->gamma.assign(n, 1e-5);
  f->vorticity.resize(n);
  f->surfactant.resize(n);
  for (size_t i = 0; i < n; ++i) {
    f->pressure[i] = random.uniform(i, 0, RandomStream::kTest, 4);
    f->vorticity[i] = random.uniform(i, 0, RandomStream::kTest, 5) - 0.5;
    f->surfactant[i] = random.uniform(i, 0, RandomStream::kTest, 6);
  }
  f->list = build_neighbor_list(f->x, n, f->ids, 1.25 * f->rule.support);
  const char* prefix = std::getenv("TFSPH_FILM_PREFIX");
  if (!(prefix && prefix[0] == '0')) partition_active(f->list, f->x.data(), f->ids, f->rule.support);
  f->scratch = f->list;
  f->h.resize(n);
  compute_numerical_height(n, f->x.data(), f->normal.data(), f->V.data(), f->list, f->rule, f->h.data());
  cache.emplace_back(std::make_pair(n, radius_spacings), std::move(f));
  return *cache.back().second;
}

template <class Pass>
void run(benchmark::State& state, Pass pass) {
  const Film& f = film(static_cast<size_t>(state.range(0)), static_cast<double>(state.range(1)));
  std::vector<double> out(3 * f.n);
  for (auto _ : state) {
    pass(f, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * f.n));
  state.counters["us_per_particle"] =
      benchmark::Counter(static_cast<double>(state.iterations() * f.n) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["candidates"] = static_cast<double>(f.list.total()) / static_cast<double>(f.n);
}

// The engine's per-step re-partition of an already partitioned list (positions unchanged here, so
// this is the check without the merge; a step's moves re-merge few particles' lists).
void BM_Partition(benchmark::State& s) {
  run(s, [](const Film& f, double*) {
    partition_active(const_cast<NeighborList&>(f.scratch), f.x.data(), f.ids, f.rule.support);
  });
}
void BM_Height(benchmark::State& s) {
  run(s, [](const Film& f, double* out) {
    compute_numerical_height(f.n, f.x.data(), f.normal.data(), f.V.data(), f.list, f.rule, out);
  });
}
void BM_Frames(benchmark::State& s) {
  run(s, [](const Film& f, double* out) {
    std::copy(f.normal.begin(), f.normal.end(), out);
    compute_normals(f.n, f.x.data(), f.list, f.rule, out);
  });
}
void BM_Divergence(benchmark::State& s) {
  run(s, [](const Film& f, double* out) {
    surface_divergence(f.n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.velocity.data(), f.list, f.rule, out);
  });
}
void BM_KappaH(benchmark::State& s) {
  run(s, [](const Film& f, double* out) {
    surface_laplacian(f.n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.h.data(), f.list, f.rule, out);
  });
}
void BM_Stiffness(benchmark::State& s) {
  run(s, [](const Film& f, double* out) {
    out[0] = laplacian_stiffness(f.n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule);
  });
}
void BM_Curvature(benchmark::State& s) {
  run(s, [](const Film& f, double* out) {
    compute_mean_curvature(f.n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule, out);
  });
}
// FilmPreliminaries' neighbour loops without solids: divergence + κ_h + stiffness in one loop and
// the curvature fit in another (as before), against all four in one loop (now).
void BM_DivergenceKappaHThenCurvature(benchmark::State& s) {
  run(s, [](const Film& f, double* out) {
    double stiffness = 0.0;
    compute_divergence_and_kappa_h(f.n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.velocity.data(), f.list,
                                   f.rule, out, out + f.n, &stiffness);
    compute_mean_curvature(f.n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule, out + 2 * f.n);
    benchmark::DoNotOptimize(stiffness);
  });
}
void BM_Preliminaries(benchmark::State& s) {
  run(s, [](const Film& f, double* out) {
    double stiffness = 0.0;
    compute_divergence_kappa_h_and_curvature(f.n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(),
                                             f.velocity.data(), f.list, f.rule, out, out + f.n, out + 2 * f.n,
                                             &stiffness);
    benchmark::DoNotOptimize(stiffness);
  });
}
void BM_Diffusion(benchmark::State& s) {
  run(s, [](const Film& f, double* out) {
    const DiffusedField fields[2] = {{f.surfactant.data(), 1e-5, out}, {f.vorticity.data(), 1e-5, out + f.n}};
    diffuse_fields(f.n, f.x.data(), f.normal.data(), f.V.data(), f.h.data(), f.list, f.rule, 1e-3, fields);
  });
}
void BM_Forces(benchmark::State& s) {
  run(s, [](const Film& f, double* out) {
    const FilmForceInput in = film_force_input(f, f.list);
    std::fill(out, out + 3 * f.n, 0.0);
    add_tangential_forces(in, kPressureForce | kViscousForce | kVorticityForce, out);
  });
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Args({10000, 4})->Args({10000, 6})->Args({160000, 6})->Unit(benchmark::kMillisecond)->MinTime(0.5);
}

}  // namespace

BENCHMARK(BM_Partition)->Apply(sizes);
BENCHMARK(BM_Height)->Apply(sizes);
BENCHMARK(BM_Frames)->Apply(sizes);
BENCHMARK(BM_Divergence)->Apply(sizes);
BENCHMARK(BM_KappaH)->Apply(sizes);
BENCHMARK(BM_Stiffness)->Apply(sizes);
BENCHMARK(BM_Curvature)->Apply(sizes);
BENCHMARK(BM_DivergenceKappaHThenCurvature)->Apply(sizes);
BENCHMARK(BM_Preliminaries)->Apply(sizes);
BENCHMARK(BM_Diffusion)->Apply(sizes);
BENCHMARK(BM_Forces)->Apply(sizes);

BENCHMARK_MAIN();
