#pragma once
// Film normals by weighted PCA of each particle's film neighbourhood (paper §7, "PCA-based
// method" of Wang et al. 2020; decisions.md item 5), with the sign kept continuous in time.
#include <cstddef>

#include "film/film_neighbors.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

// PCA weight of a neighbour at 3D distance d: 1 − (d/H)³, the authors' weight (reference-code.md
// §1.4) with their 1.5H search radius replaced by H, since our film neighbours end at H.
inline double pca_weight(double distance, double support) {
  const double q = distance / support;
  return q < 1.0 ? 1.0 - q * q * q : 0.0;
}

// For each owned i, fit a plane to i (weight 1) and its film neighbours (rule applied with the
// *previous* normals of i and j, which `normal` holds on entry for owned particles and ghosts),
// weights pca_weight, about the weighted centroid; the new normal is the least-variance direction,
// signed to agree with i's previous normal (left as computed when that is zero). Owned normals are
// overwritten only after all are computed. A particle without a plane (fewer than two neighbours,
// or all collinear) keeps its previous normal. Returns the number of such particles.
// Neighbours are visited in list order, so the result is a pure function of positions, previous
// normals and ids (the same on any rank count).
//
// First step of a run (no previous normals): set the normals to zero, call this with
// min_normal_dot = −1, then orient_outward (closed surfaces) or orient_along (open ones), bring
// the ghosts up to date, and call it again with the real rule.
size_t compute_normals(size_t n_owned, const double* x, const NeighborList& neighbors, const FilmNeighborRule& rule,
                       double* normal);

// Flip owned normals that point towards `centre`: n·(x − centre) >= 0 afterwards.
void orient_outward(size_t n_owned, const double* x, const double centre[3], double* normal);

// Flip owned normals so that n·direction >= 0 (open films with a known side).
void orient_along(size_t n_owned, const double direction[3], double* normal);

}  // namespace tfsph
