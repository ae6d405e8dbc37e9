#pragma once
// Free-edge tension: not in the paper. A film's free edge (a puncture hole, a torn sheet) is
// pulled into the film by both surfaces, 2γ per unit edge length; that line force drives the
// Taylor (1959) – Culick (1960) retraction at v = √(2γ/(ρ·2h)) (2h the full thickness). The
// paper's forces (Algorithm 2) have no such term: the capillary force is normal, and the
// tangential pressure of eq. (20) sees a free edge only through the height deficit.
//
// Edge detection by the neighbourhood's offset: with A_j = V_j/h_j and W = quintic2d on the
// separation r̃_ij = P_i(x_j − x_i) projected into i's tangent plane (self included in c_i),
//   c_i = Σ_j A_j W_ij,   m_i = Σ_j A_j W_ij r̃_ij,   e_i = |m_i| / (c_i H),
// e_i ≈ 0 inside the film and e_edge (straight_edge_offset(), 0.118 at H = 4Δx) on the outer row
// of a straight edge of a square lattice; the next row in has only 0.024. (A coverage c_i alone
// does not work: V_j/h_j grows where h drops at the edge, so c_i stays ≈ 1 there.)
// Weight w_i = clamp((e_i/e_edge − t)/(1 − t), 0, 1), t = film.edge_threshold, so on a lattice
// only the outer row carries the force; each edge particle gets the line force of its width
// ℓ_i = √A_i:
//   f_i = 2 γ_i ℓ_i w_i m_i/|m_i|  (into the film),   a_i = f_i / (2 m_i)  (the whole particle).
#include <cstddef>

#include "film/film_neighbors.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

// Adds a_i for owned particles (boundary[i] != 0 are skipped). Reads x, n, V, h of neighbours.
void add_edge_tension(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                      const double* mass, const double* h, const double* gamma, const double* boundary,
                      const NeighborList& neighbors, const FilmNeighborRule& rule, double threshold,
                      double kernel_radius, double* acceleration);

// e_i for owned particles (tests, diagnostics).
void edge_offset(size_t n_owned, const double* x, const double* normal, const double* half_volume, const double* h,
                 const NeighborList& neighbors, const FilmNeighborRule& rule, double* offset);

// e on the outer row of a straight edge of a square lattice with H = kernel_radius spacings.
double straight_edge_offset(double kernel_radius);

// The edge weight w = clamp((e/e_edge − t)/(1 − t), 0, 1), t = film.edge_threshold (t ≥ 1: a
// step, 1 from e_edge on). The one definition: the edge tension and the edge erosion
// (transitions/transitions.hpp) see the same edge.
double edge_weight(double offset, double straight_edge_offset, double threshold);

}  // namespace tfsph
