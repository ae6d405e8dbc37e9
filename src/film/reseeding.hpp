#pragma once
// Reseeding at rims (paper §7.3; reference-code.md §1.13, with counter-based random numbers and
// an unbiased offset). Plain functions: which rim particles reseed, where, and with which id.
// The solver (FilmSolver's FilmReseed pass) copies the parent's fields and adds the particles.
//
// For each owned rim particle i (boundary != 0): j = its nearest fluid film neighbour (3D
// distance, ties to the lower id), skipping fluid within 0.05 Δx of a wall. The gap is φ_j
// (distance of j to i's solid, when i has one) or else |x_i − x_j|. If gap > threshold·Δx, then
// with probability p (uniform draw 0 of CounterRandom(seed) keyed (rim id, step, kReseeding)) a
// particle k is added at (x_i + x_j)/2 + s, s = σΔx (ξ1 t1 + ξ2 t2), σ = film.reseeding.perturbation,
// with ξ1, ξ2 uniform in [−1, 1) (draws 1 and 2) along tangent_basis(n_j) of geometry/local_frame.hpp; if that point lies
// closer than `wall_margin` to i's solid it is moved out along the wall normal to the margin.
// Its id is reseed_id(rim id, step): one child per rim particle and step, so ids are unique.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "boundary/implicit_solid.hpp"
#include "film/film_neighbors.hpp"
#include "film/film_params.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

// (1 << 63) | (step << 28) | rim_id, kind 10 of particles/particle_ids.hpp. Throws tfsph::Error
// when rim_id >= 2^28 or step >= 2^34 (bits 63..62 hold the kind).
std::uint64_t reseed_id(std::uint64_t rim_id, std::uint64_t step);

// Whether the step [time, time + dt] reseeds: interval 0 = every step; otherwise when the step
// crosses (or ends on) a multiple of the interval, floor((t + dt)/interval) > floor(t/interval).
bool is_reseeding_step(double time, double dt, double interval);

struct ReseedInput {
  size_t n_owned = 0;
  const double* x = nullptr;         // owned and ghosts
  const double* normal = nullptr;    // owned and ghosts
  const double* boundary = nullptr;  // owned and ghosts
  const std::uint64_t* ids = nullptr;
  const NeighborList* neighbors = nullptr;
  FilmNeighborRule rule{0.0, 0.2};
  const std::vector<ImplicitSolid>* solids = nullptr;  // may be empty
  double time = 0.0;                 // time of the positions (end of the step) [s]
  double spacing = 0.0;              // Δx [m]
  double wall_margin = 0.0;          // [m]
  FilmReseedSettings settings;
  std::uint64_t seed = 1;
  std::uint64_t step = 0;
};

struct ReseedChild {
  std::uint64_t id = 0;
  size_t rim = 0;     // index of the rim particle (owned)
  size_t parent = 0;  // index of the fluid particle j it copies (owned or ghost)
  double x[3] = {0.0, 0.0, 0.0};
};

// The children of this rank's owned rim particles, in owned-index order. Throws tfsph::Error
// (reseed_id) on an id overflow; callers on several ranks wrap it in run_collective.
std::vector<ReseedChild> find_reseed_children(const ReseedInput& input);

}  // namespace tfsph
