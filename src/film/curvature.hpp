#pragma once
// Mean curvature of the film's centre surface (paper §6.4, eq. 21). 2κ_c is the surface Laplacian
// of the height function z_j = (x_j − x_i)·n_i of the neighbours over i's tangent plane; eq. (21)
// writes it with the Spiky kernel as
//   2κ_c,i = Σ_j A_j z_j 2|∇W(r~_ij)| / |r~_ij|,   A_j = V_j / h_j.
// Sign (decisions.md item 3): outward normals on a sphere give 2κ_c = −2/R.
//
// On irregular particles eq. (21) as written is biased and noisy (docs/validation/curvature.md):
// (a) the area weights A_j = V_j/h_j are off by the sampling's density error (h includes the self
// term), which scales the whole sum: 10% low on a sphere at H = 4 dx; (b) a PCA normal tilted by δ
// leaks δ·Σ_j A_j ξ_j 2|∇W|/|r~| into it, which only cancels for symmetric neighbourhoods; (c) an
// anisotropic neighbourhood weights the two principal curvatures unequally. The default scheme
// removes all three by solving for the local quadric, weighted by the Spiky kernel's gradient.
#include <cstddef>

#include "film/film_neighbors.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

enum class CurvatureScheme {
  // Default. Weighted least squares fit of z = g·ξ + ½ ξᵀKξ over the film neighbours with the
  // Spiky gradient weights A_j |∇W_ij|, returning 2κ_c = tr K: the same neighbours, kernel, area
  // weights and frame as eq. (21). It is exact for any quadric under any sampling, insensitive to
  // a small normal tilt (g absorbs it), and the least sensitive of the three schemes to particles
  // lying off the smooth surface. Falls back to kNormalisedLaplacian where the fit is singular
  // (fewer than 5 neighbours, or all on a line).
  kQuadraticFit,
  // Eq. (21) divided by its own discrete kernel moment ½ Σ_j A_j |∇W_ij| |r~_ij| (continuum value
  // 1): exact for a paraboloid z = κ r²/2 under any sampling, which removes (a).
  kNormalisedLaplacian,
  // Eq. (21) exactly as written.
  kPaperLaplacian,
};

struct CurvatureOptions {
  CurvatureScheme scheme = CurvatureScheme::kQuadraticFit;
  // Laplacian schemes only: apply g_i⁻¹ of eq. (14) to ∇W, with the metric g_i = I + ∇z∇zᵀ of the
  // height function at i (∇z from the kernel-corrected gradient of z). Measured to change κ_c by
  // < 0.1% of max|κ| (docs/validation/curvature.md), so off by default.
  bool metric = false;
};

// For each owned i, 2κ_c,i [1/m] over its film neighbours (rule with current normals). |r~_ij|
// is floored at 1e-3 H where it divides: two particles stacked along the normal would otherwise get
// an unbounded weight (the Spiky slope stays finite at r~ = 0); on a smooth surface such a pair
// has z_j ~ 1e-6 H² κ, so the floor changes nothing else. Particles without film neighbours get 0.
// Reads x, normal, V and h of owned particles and ghosts; visits neighbours in list order.
// With `boundary` (0 fluid, != 0 rim; given when solids exist, null = every particle is fluid) a
// rim neighbour's area A_j is replaced by A_i, as in the other operators near walls: a rim
// particle's own h is that of a half neighbourhood, so its V/h would double its weight.
void compute_mean_curvature(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                            const double* h, const NeighborList& neighbors, const FilmNeighborRule& rule,
                            double* two_kappa_c, const CurvatureOptions& options = {},
                            const double* boundary = nullptr);

// FilmPreliminaries without solids: compute_divergence_and_kappa_h (∇_s·u of eqs. 15–17, κ_h and,
// with `stiffness`, laplacian_stiffness) and compute_mean_curvature with the default options and
// no boundary, in one neighbour loop. Every result is bitwise that of the separate calls.
void compute_divergence_kappa_h_and_curvature(size_t n_owned, const double* x, const double* normal,
                                              const double* half_volume, const double* h, const double* velocity,
                                              const NeighborList& neighbors, const FilmNeighborRule& rule,
                                              double* divergence, double* kappa_h, double* two_kappa_c,
                                              double* stiffness = nullptr);

// "fit", "normalised" or "paper" (deck values); anything else throws tfsph::Error.
CurvatureScheme parse_curvature_scheme(const char* name);
const char* curvature_scheme_name(CurvatureScheme scheme);

}  // namespace tfsph
