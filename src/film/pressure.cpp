#include "film/pressure.hpp"

#include "film/film_operators.hpp"
#include "film/film_params.hpp"

namespace tfsph {

namespace {
// κ_h = ½ ∇²_s h from the sum Σ A_j (h_j − h_i) L_ij.
void halve(size_t n_owned, double* kappa_h) {
  for (size_t i = 0; i < n_owned; ++i) kappa_h[i] *= 0.5;
}
}  // namespace

void compute_kappa_h(size_t n_owned, const double* x, const double* normal, const double* half_volume, const double* h,
                     const NeighborList& neighbors, const FilmNeighborRule& rule, double* kappa_h, const double* skip) {
  surface_laplacian(n_owned, x, normal, half_volume, h, h, neighbors, rule, kappa_h, skip);
  halve(n_owned, kappa_h);
}

void compute_divergence_and_kappa_h(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                                    const double* h, const double* velocity, const NeighborList& neighbors,
                                    const FilmNeighborRule& rule, double* divergence, double* kappa_h,
                                    double* stiffness) {
  if (stiffness)
    *stiffness = surface_divergence_laplacian_and_stiffness(n_owned, x, normal, half_volume, h, velocity, h, neighbors,
                                                            rule, divergence, kappa_h);
  else
    surface_divergence_and_laplacian(n_owned, x, normal, half_volume, h, velocity, h, neighbors, rule, divergence, kappa_h);
  halve(n_owned, kappa_h);
}

PressureCoefficients pressure_coefficients(const FilmParams& params) {
  PressureCoefficients c;
  c.height_stiffness = params.alpha_h * params.height_pressure_scale();
  c.rest_half_thickness = params.rest_half_thickness;
  c.height_offset = params.height_pressure_offset;
  c.curvature_factor = 2.0 * params.alpha_k;
  c.divergence_factor = 2.0 * params.alpha_d * params.viscosity;
  return c;
}

void compute_pressure(size_t n_owned, const double* h, const double* gamma, const double* kappa_h,
                      const double* divergence, const PressureCoefficients& c, double* pressure) {
  const double offset = c.height_offset ? 1.0 : 0.0;
  for (size_t i = 0; i < n_owned; ++i) {
    pressure[i] = c.height_stiffness * (h[i] / c.rest_half_thickness - offset) -
                  c.curvature_factor * gamma[i] * kappa_h[i] - c.divergence_factor * divergence[i];
  }
}

}  // namespace tfsph
