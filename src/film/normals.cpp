#include "film/normals.hpp"

#include <cmath>
#include <vector>

#include "geometry/plane_fit.hpp"
#include "geometry/vec3.hpp"

namespace tfsph {

size_t compute_normals(size_t n_owned, const double* x, const NeighborList& neighbors, const FilmNeighborRule& rule,
                       double* normal) {
  std::vector<double> fresh(3 * n_owned);
  size_t kept = 0;
  for (size_t i = 0; i < n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double* ni = &normal[3 * i];
    PlaneFitAccumulator fit;
    const double self[3] = {0.0, 0.0, 0.0};
    fit.add(self, 1.0);
    for (std::uint32_t j : neighbors.of(i)) {
      const double* xj = &x[3 * j];
      if (!is_film_neighbor(rule, xi, ni, xj, &normal[3 * j])) continue;
      double d[3];
      vec3::sub(xj, xi, d);  // offsets from x_i keep the covariance free of cancellation
      fit.add(d, pca_weight(vec3::norm(d), rule.support));
    }
    double n[3];
    if (!fit.normal(n)) {
      for (int k = 0; k < 3; ++k) fresh[3 * i + k] = ni[k];
      ++kept;
      continue;
    }
    const double sign = vec3::dot(n, ni) < 0.0 ? -1.0 : 1.0;
    for (int k = 0; k < 3; ++k) fresh[3 * i + k] = sign * n[k];
  }
  for (size_t k = 0; k < 3 * n_owned; ++k) normal[k] = fresh[k];
  return kept;
}

void orient_outward(size_t n_owned, const double* x, const double centre[3], double* normal) {
  for (size_t i = 0; i < n_owned; ++i) {
    double d[3];
    vec3::sub(&x[3 * i], centre, d);
    if (vec3::dot(d, &normal[3 * i]) < 0.0)
      for (int k = 0; k < 3; ++k) normal[3 * i + k] = -normal[3 * i + k];
  }
}

void orient_along(size_t n_owned, const double direction[3], double* normal) {
  for (size_t i = 0; i < n_owned; ++i)
    if (vec3::dot(direction, &normal[3 * i]) < 0.0)
      for (int k = 0; k < 3; ++k) normal[3 * i + k] = -normal[3 * i + k];
}

}  // namespace tfsph
