#include "film/transport.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include "film/film_operators.hpp"

namespace tfsph {

void compute_surface_tension(size_t n_owned, const double* surfactant, double gamma0, double gamma_a, double* gamma) {
  for (size_t i = 0; i < n_owned; ++i) gamma[i] = gamma0 - gamma_a * surfactant[i];
}

void diffuse_fields(size_t n_owned, const double* x, const double* normal, const double* half_volume, const double* h,
                    const NeighborList& neighbors, const FilmNeighborRule& rule, double dt,
                    std::span<const DiffusedField> fields, const double* boundary) {
  const double H = rule.support;
  std::vector<double> flux(fields.size());
  for (size_t i = 0; i < n_owned; ++i) {
    for (double& f : flux) f = 0.0;
    if (boundary && boundary[i] != 0.0) {
      for (const DiffusedField& field : fields) field.updated[i] = field.value[i];
      continue;
    }
    const double area_i = half_volume[i] / h[i];
    FilmPair pair;
    for (std::uint32_t j : neighbors.of(i)) {
      if (boundary && boundary[j] != 0.0) continue;
      const double* xj = &x[3 * j];
      const double* nj = &normal[3 * j];
      if (!film_pair(rule, &x[3 * i], &normal[3 * i], xj, nj, pair)) continue;
      double r_ji[3];
      vec3::sub(xj, &x[3 * i], r_ji);
      const double weight_ij = laplacian_weight(pair.rt_len, H);
      const double weight_ji = laplacian_weight(tangential_distance(r_ji, nj), H);
      const double c = (area_i * (half_volume[j] / h[j])) * (0.5 * (weight_ij + weight_ji));
      for (size_t f = 0; f < fields.size(); ++f) flux[f] += c * (fields[f].value[j] - fields[f].value[i]);
    }
    for (size_t f = 0; f < fields.size(); ++f)
      fields[f].updated[i] = fields[f].value[i] + dt * fields[f].diffusivity * flux[f] / area_i;
  }
}

double vortex_profile(double distance, double radius) {
  if (!(distance < radius)) return 0.0;
  return 0.5 * (1.0 + std::cos(std::numbers::pi * distance / radius));
}

}  // namespace tfsph
