#include "film/height.hpp"

#include "geometry/local_frame.hpp"
#include "kernels/kernels2d.hpp"

namespace tfsph {

void compute_numerical_height(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                              const NeighborList& neighbors, const FilmNeighborRule& rule, double* h) {
  const double H = rule.support;
  const double self_weight = kernels::quintic2d(0.0, H);
  for (size_t i = 0; i < n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double* ni = &normal[3 * i];
    double sum = half_volume[i] * self_weight;
    for (std::uint32_t j : neighbors.of(i)) {
      const double* xj = &x[3 * j];
      if (!is_film_neighbor(rule, xi, ni, xj, &normal[3 * j])) continue;
      double r[3];
      vec3::sub(xi, xj, r);
      sum += half_volume[j] * kernels::quintic2d(tangential_distance(r, ni), H);
    }
    h[i] = sum;
  }
}

}  // namespace tfsph
