#pragma once
// The per-particle arrays a film pass reads, for the kernels' tests and benchmarks
// (tests/film/test_film_simd.cpp, benchmarks/bench_film.cpp); each fills them with its own film.
#include <cstdint>
#include <vector>

#include "film/film_forces.hpp"
#include "film/film_neighbors.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

struct FilmPassArrays {
  size_t n = 0;
  std::vector<double> x, normal, velocity, V, h, mass, pressure, gamma, vorticity, surfactant;
  std::vector<std::uint64_t> ids;
  NeighborList list;
  FilmNeighborRule rule{0.0, 0.2};
};

// FilmForces' input on these arrays with `list`: μ = 1e-3 Pa·s, vorticity confinement 1.
inline FilmForceInput film_force_input(const FilmPassArrays& f, const NeighborList& list) {
  FilmForceInput in;
  in.n_owned = f.n;
  in.x = f.x.data();
  in.normal = f.normal.data();
  in.velocity = f.velocity.data();
  in.half_volume = f.V.data();
  in.mass = f.mass.data();
  in.h = f.h.data();
  in.pressure = f.pressure.data();
  in.gamma = f.gamma.data();
  in.vorticity = f.vorticity.data();
  in.neighbors = &list;
  in.rule = f.rule;
  in.viscosity = 1e-3;
  in.vorticity_confinement = 1.0;
  return in;
}

}  // namespace tfsph
