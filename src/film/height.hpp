#pragma once
// Numerical half-height of the film, eq. (11): h_i = Σ_j V_j W(r~_ij), self included.
#include <cstddef>

#include "film/film_neighbors.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

// For each owned i: h_i = V_i W(0) + Σ_{film neighbours j} V_j W(|r~_ij|), with the quintic
// kernel of support rule.support (paper §6.2) and r~_ij the part of x_i − x_j tangential to n_i.
// half_volume V [m³] and h [m]; normals must be current (owned and ghosts).
void compute_numerical_height(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                              const NeighborList& neighbors, const FilmNeighborRule& rule, double* h);

}  // namespace tfsph
