#pragma once
// Film pressure, the state equation (20) in tfsph's SI normalisation (decisions.md item 2):
//
//   p_i = α_h ρc² (h_i/h0 − 1) − α_k 2γ_i (κ_h)_i − α_d 2μ (∇_s·u_s)_i,   c² = γ0/(ρ h0),
//
// so α_h is a dimensionless stiffness relative to the capillary speed scale c and α_k = α_d = 1
// give the physical coefficients of the momentum equation (7): ρ Du/Dt ∋ 2∇_s(κ_h γ + μ∇_s·u_s).
// Eq. (7)/(28) as printed lost the μ of the divergence term (from the viscous normal stress
// 2μ ∂w/∂z = −2μ ∇_s·u_s, eq. 27); without it the term is not a stress. Signs: the force is
// −V∇p (film_forces.hpp), so a thickness bump (h > h0, κ_h < 0) has a higher pressure and
// spreads, and compression (∇·u < 0) is resisted.
//
// The "−1": with height_pressure_offset = false the height term is α_h ρc² h/h0, a background
// pressure. Through the symmetric gradient a uniform positive pressure pushes particles from
// dense to sparse regions (it is ∝ ∇h), which keeps the distribution even and avoids the tensile
// clumping of SPH under negative pressure. The jittered flat-film validation decides: without
// the −1 the closest pair stays above 0.35Δx and std(h) falls by 40%; with it pairs close to
// 0.02–0.09Δx (docs/validation/film_dynamics.md).
#include <cstddef>

#include "film/film_neighbors.hpp"
#include "neighbors/neighbor_list.hpp"

namespace tfsph {

struct FilmParams;

// κ_h = ½ ∇²_s h (paper §4), the sum of Algorithm 1 line 4 (which omits the ½) halved.
// With `skip` (the boundary field when solids exist: 0 fluid, != 0 rim) a fluid i sums over
// fluid neighbours only, since a rim particle's h is that of a half neighbourhood and would read
// as a steep thickness drop; rim particles get 0 (surface_laplacian's skip mask).
void compute_kappa_h(size_t n_owned, const double* x, const double* normal, const double* half_volume, const double* h,
                     const NeighborList& neighbors, const FilmNeighborRule& rule, double* kappa_h,
                     const double* skip = nullptr);

// compute_kappa_h without solids, together with ∇_s·u (eqs. 15–17) in one neighbour loop
// (surface_divergence_and_laplacian): both results bitwise as from the separate calls. With
// `stiffness`, the same loop also gives laplacian_stiffness (this rank's, for the time step).
void compute_divergence_and_kappa_h(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                                    const double* h, const double* velocity, const NeighborList& neighbors,
                                    const FilmNeighborRule& rule, double* divergence, double* kappa_h,
                                    double* stiffness = nullptr);

// Coefficients of eq. (20) in SI.
struct PressureCoefficients {
  double height_stiffness = 0.0;     // α_h ρc² = α_h γ0/h0 [Pa]
  double rest_half_thickness = 1.0;  // h0 [m]
  bool height_offset = false;        // keep the "−1"
  double curvature_factor = 0.0;     // 2α_k (multiplies γ κ_h)
  double divergence_factor = 0.0;    // 2α_d μ [Pa·s]
};
PressureCoefficients pressure_coefficients(const FilmParams& params);

// p_i for owned particles (local: no neighbours).
void compute_pressure(size_t n_owned, const double* h, const double* gamma, const double* kappa_h,
                      const double* divergence, const PressureCoefficients& coefficients, double* pressure);

}  // namespace tfsph
