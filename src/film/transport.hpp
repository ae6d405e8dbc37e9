#pragma once
// Carried scalars of the film: surfactant Γ (surface tension, §5) and vorticity ζ (§6.4).
#include <cstddef>
#include <span>

#include "film/film_neighbors.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

// Algorithm 1 line 1, the linearised Langmuir law of §5: γ_i = γ0 − γa Γ_i.
void compute_surface_tension(size_t n_owned, const double* surfactant, double gamma0, double gamma_a, double* gamma);

// One scalar to diffuse: `updated` (owned particles) receives value + dt·D·∇²value.
struct DiffusedField {
  const double* value = nullptr;  // owned and ghosts
  double diffusivity = 0.0;       // D [m²/s]
  double* updated = nullptr;      // owned; must not alias `value`
};

// Explicit diffusion step of Algorithm 3 line 4 (eq. 9), in a flux form that conserves
// Σ_i A_i c_i (A = V/h) to round-off:
//     c_i += dt D / A_i · Σ_j A_i A_j L̄_ij (c_j − c_i),
//     L̄_ij = ½ (2|∇W(r~_ij)|/|r~_ij| + 2|∇W(r~_ji)|/|r~_ji|),
// where r~_ij is tangential to n_i and r~_ji to n_j. Alg. 3 line 4 itself is
// c_i += dt D Σ_j A_j (c_j − c_i) L_ij: its pair fluxes A_i A_j L_ij differ from A_j A_i L_ji on
// a curved film, so the total drifts. Here each pair flux is antisymmetric bit for bit (the film
// neighbour rule is symmetric), and the values equal Alg. 3's on a flat film. Every field shares
// one pass over the pair geometry. Stable while dt·D·max_i Σ_j A_j L̄_ij <= 1 (film_stable_dt).
// With `boundary` (0 fluid, != 0 rim; given when solids exist, null = all fluid) rim particles
// keep their values and take no part in the fluid's fluxes: nothing diffuses into a solid, and
// a rim's doubled V/h never enters a weight. Σ A_i c_i over the fluid is then conserved.
void diffuse_fields(size_t n_owned, const double* x, const double* normal, const double* half_volume, const double* h,
                    const NeighborList& neighbors, const FilmNeighborRule& rule, double dt,
                    std::span<const DiffusedField> fields, const double* boundary = nullptr);

// Compact profile of one seeded vortex at distance d from its centre: ½(1 + cos(π d/radius))
// inside the radius, 0 outside (the authors' cosine ring reaches the whole surface,
// reference-code.md §1.16; ours stops at the radius).
double vortex_profile(double distance, double radius);

}  // namespace tfsph
