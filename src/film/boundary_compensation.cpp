#include "film/boundary_compensation.hpp"

#include "geometry/local_frame.hpp"
#include "geometry/vec3.hpp"
#include "kernels/kernels2d.hpp"

namespace tfsph {

void compute_compensated_height(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                                const double* boundary, const NeighborList& neighbors, const FilmNeighborRule& rule,
                                const HeightCompensation& options, double* h) {
  const double H = rule.support;
  const double self_weight = kernels::quintic2d(0.0, H);
  for (size_t i = 0; i < n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double* ni = &normal[3 * i];
    const bool fluid = boundary[i] == 0.0;
    // B: the nearest rim neighbour (list order is ascending id, so a tie keeps the lower id).
    bool has_rim = false;
    double beta[3] = {0.0, 0.0, 0.0}, best = 0.0;
    if (fluid && options.mirror) {
      for (std::uint32_t j : neighbors.of(i)) {
        if (boundary[j] == 0.0) continue;
        const double* xj = &x[3 * j];
        if (!is_film_neighbor(rule, xi, ni, xj, &normal[3 * j])) continue;
        double d[3];
        vec3::sub(xj, xi, d);
        const double d2 = vec3::dot(d, d);
        if (!has_rim || d2 < best) {
          has_rim = true;
          best = d2;
          tangential_part(d, ni, beta);
        }
      }
    }
    if (has_rim && options.solids) {
      // Re-find B's solid (B is the nearest rim neighbour found above) and project on its normal.
      for (std::uint32_t j : neighbors.of(i)) {
        if (boundary[j] == 0.0) continue;
        const double* xj = &x[3 * j];
        if (!is_film_neighbor(rule, xi, ni, xj, &normal[3 * j])) continue;
        double d[3];
        vec3::sub(xj, xi, d);
        if (vec3::dot(d, d) != best) continue;
        const long k = static_cast<long>(boundary[j]) - 1;
        if (k >= 0 && static_cast<size_t>(k) < options.solids->size()) {
          const SolidDistance wall = solid_distance((*options.solids)[static_cast<size_t>(k)], xi, options.time);
          const double along = vec3::dot(d, wall.normal);
          double projected[3];
          for (int c = 0; c < 3; ++c) projected[c] = along * wall.normal[c];
          tangential_part(projected, ni, beta);
        }
        break;
      }
    }
    const double beta_len = vec3::norm(beta);
    const double limit = -beta_len * (beta_len + options.secant_offset);
    double sum = half_volume[i] * self_weight;
    for (std::uint32_t j : neighbors.of(i)) {
      const double* xj = &x[3 * j];
      if (fluid && !options.rim_neighbours && boundary[j] != 0.0) continue;
      if (!is_film_neighbor(rule, xi, ni, xj, &normal[3 * j])) continue;
      double r[3];
      vec3::sub(xi, xj, r);
      const double w = half_volume[j] * kernels::quintic2d(tangential_distance(r, ni), H);
      // r = x_i − x_j, so P_i(x_j − x_i)·β = −P_i(r)·β = −r·β (β is tangential).
      const bool cloned = has_rim && -vec3::dot(r, beta) < limit;
      sum += cloned ? 2.0 * w : w;
    }
    h[i] = sum;
  }
}

}  // namespace tfsph
