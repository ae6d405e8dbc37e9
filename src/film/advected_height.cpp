#include "film/advected_height.hpp"

#include <cmath>

#include "geometry/vec3.hpp"

namespace tfsph {

void advect_height(size_t n_owned, const double* divergence, double dt, double* h_adv) {
  for (size_t i = 0; i < n_owned; ++i) h_adv[i] -= h_adv[i] * divergence[i] * dt;
}

void surface_dilatation(size_t n_owned, const double* tangential_divergence, const double* two_kappa_c,
                        const double* velocity, const double* normal, double* dilatation) {
  for (size_t i = 0; i < n_owned; ++i)
    dilatation[i] = tangential_divergence[i] - two_kappa_c[i] * vec3::dot(&velocity[3 * i], &normal[3 * i]);
}

void blend_advected_height(size_t n_owned, const double* h, double alpha, double* h_adv) {
  if (alpha == 0.0) return;
  const double keep = 1.0 - alpha;
  for (size_t i = 0; i < n_owned; ++i) h_adv[i] = keep * h_adv[i] + alpha * h[i];
}

double advected_height_blend_factor(double rate, double dt) {
  return rate > 0.0 ? -std::expm1(-rate * dt) : 0.0;
}

void add_advected_volume(size_t n_owned, const double* half_volume, const double* h, const double* h_adv,
                         ExactAccumulator& volume, ExactAccumulator& advected_volume) {
  for (size_t i = 0; i < n_owned; ++i) {
    volume.add(half_volume[i]);
    advected_volume.add(half_volume[i] / h[i] * h_adv[i]);
  }
}

void renormalise_advected_height(size_t n_owned, double volume, double advected_volume, double* h_adv) {
  if (!(advected_volume > 0.0)) return;
  const double factor = volume / advected_volume;
  for (size_t i = 0; i < n_owned; ++i) h_adv[i] *= factor;
}

}  // namespace tfsph
