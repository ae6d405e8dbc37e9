#pragma once
// Numerical height next to rims with the clone-stamp compensation of §7.4 / Fig. 12.
//
// For a fluid particle i whose film neighbours include rim particles: B = the nearest rim
// neighbour (3D distance, ties to the lower id), β = P_i(x_B − x_i) its tangential offset. The
// neighbourhood is cut near B; the disk cap on the far side, beyond the secant through the
// mirror point B′ = x_i − β (perpendicular to β), is the mirror image of the missing part for a
// straight rim, so every neighbour j with P_i(x_j − x_i)·β < −|β|(|β| + δ) counts twice (δ =
// HeightCompensation::secant_offset, Δx/2 in the solver):
//     h_i = V_i W(0) + Σ_j c_ij V_j W(|r~_ij|),   c_ij = 2 beyond the secant, else 1.
// Rim neighbours count once (they are the row the mirror reflects about; see the
// StraightEdgeHeightWithinTwoPercent and CircularRimHeight tests of tests/film/test_film_boundaries.cpp, which
// measure this against the authors' exclusion of rim particles). Rim particles themselves get the plain eq. (11) sum.
// Fluid particles without rim neighbours get exactly compute_numerical_height's sum.
#include <cstddef>

#include <vector>

#include "boundary/implicit_solid.hpp"
#include "film/film_neighbors.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

struct HeightCompensation {
  bool mirror = true;          // the clone-stamp weight 2; false: plain sums (with the rim rule below)
  bool rim_neighbours = true;  // rim neighbours count in a fluid particle's h (false: the authors' rule)
  // When B's solid is known (boundary[B] = k + 1, solids[k]), β is taken along that solid's wall
  // normal at x_i: β = ((x_B − x_i)·n_w) n_w, then made tangential. The raw offset x_B − x_i is
  // tilted by up to 30° on a hexagonal row (B is one of two equally near rim particles), which
  // tilts the secant and over-counts a lopsided cap (12% too thick next to a straight edge,
  // test_film_boundaries); along the normal the stamp is exact for a straight row.
  const std::vector<ImplicitSolid>* solids = nullptr;
  double time = 0.0;  // time of the positions, for moving solids [s]
  // The secant lies this much beyond B′ [m]. A counted rim row stands for a strip half a spacing
  // wide, so the sampled area ends Δx/2 beyond it and the mirror of that edge is |β| + Δx/2 from
  // x_i: use 0.5 Δx with rim_neighbours. On a straight lattice this changes nothing (the row
  // through B′ mirrors the rim row itself and must count once either way); on a curved rim it keeps
  // the row through B′, which bends away from the secant, from being counted twice (+23% at
  // R = 15 Δx, test_film_boundaries).
  double secant_offset = 0.0;
};

// boundary: 0 fluid, != 0 rim (film_fields.hpp). Other arguments as compute_numerical_height.
void compute_compensated_height(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                                const double* boundary, const NeighborList& neighbors, const FilmNeighborRule& rule,
                                const HeightCompensation& options, double* h);

}  // namespace tfsph
