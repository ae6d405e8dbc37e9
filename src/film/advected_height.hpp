#pragma once
// Advected half-height ĥ (eq. 12), used for the interference colour only (decisions.md item 6).
#include <cstddef>

#include "core/exact_sum.hpp"

namespace tfsph {

// Dĥ/Dt = −ĥ ∇_s·u, one explicit step ĥ_i *= (1 − dt·div_i) (Algorithm 3 line 3).
// `divergence` should be the full surface divergence ∇_s·u = ∇_s·u_s − 2κ_c (u·n) (see
// surface_dilatation): eq. (12) keeps only ∇_s·u_s, which is exact for flat films but misses the
// thinning of a curved film moving along its normal (a growing bubble); the renormalisation
// would then hide the error globally but not locally.
void advect_height(size_t n_owned, const double* divergence, double dt, double* h_adv);

// The rate of area change ∇_s·u = ∇_s·u_s + (u·n)∇_s·n with ∇_s·n = −2κ_c (decisions.md item 3
// sign: a sphere with outward normals has 2κ_c = −2/R, and an expanding one dilates at 2Ṙ/R).
void surface_dilatation(size_t n_owned, const double* tangential_divergence, const double* two_kappa_c,
                        const double* velocity, const double* normal, double* dilatation);

// The authors' blend (reference-code.md §1.10): ĥ_i = (1 − α) ĥ_i + α h_i, α in [0, 1]. ĥ is only
// advected, so per-step noise in ∇_s·u accumulates in it as particle-scale speckle; the blend
// relaxes it towards the SPH height h. α = 0 leaves ĥ bitwise unchanged, α = 1 gives h.
void blend_advected_height(size_t n_owned, const double* h, double alpha, double* h_adv);

// Per-step α for a relaxation rate r [1/s]: α = 1 − exp(−r dt), the exact step of dĥ/dt = r (h − ĥ)
// with h held fixed, so the smoothing per second does not depend on dt (the authors' fixed α does).
double advected_height_blend_factor(double rate, double dt);

// Local parts of the renormalisation sums (paper §6.1): Σ V_i and Σ (V_i/h_i) ĥ_i.
void add_advected_volume(size_t n_owned, const double* half_volume, const double* h, const double* h_adv,
                         ExactAccumulator& volume, ExactAccumulator& advected_volume);

// Scale ĥ so that Σ (V_i/h_i) ĥ_i equals Σ V_i: ĥ_i *= volume/advected_volume (no change when the
// advected volume is not positive).
void renormalise_advected_height(size_t n_owned, double volume, double advected_volume, double* h_adv);

}  // namespace tfsph
