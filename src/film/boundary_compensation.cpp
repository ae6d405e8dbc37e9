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
    // B: the nearest rim neighbour (the accepted candidates, inside H, come in ascending id, so a tie keeps the lower id).
    bool has_rim = false;
    double beta[3] = {0.0, 0.0, 0.0}, best = 0.0, to_b[3] = {0.0, 0.0, 0.0};
    std::uint32_t b = 0;
    if (fluid && options.mirror) {
      for (std::uint32_t j : neighbors.within(i, rule.support)) {
        if (boundary[j] == 0.0) continue;
        const double* xj = &x[3 * j];
        if (!is_film_neighbor(rule, xi, ni, xj, &normal[3 * j])) continue;
        double d[3];
        vec3::sub(xj, xi, d);
        const double d2 = vec3::dot(d, d);
        if (!has_rim || d2 < best) {
          has_rim = true;
          best = d2;
          b = j;
          for (int c = 0; c < 3; ++c) to_b[c] = d[c];
        }
      }
    }
    if (has_rim) {
      const ImplicitSolid* solid = options.solids ? solid_of(*options.solids, boundary[b]) : nullptr;
      if (solid) {
        // Project x_B − x_i on B's solid's wall normal at x_i (see HeightCompensation::solids).
        const SolidDistance wall = solid_distance(*solid, xi, options.time);
        const double along = vec3::dot(to_b, wall.normal);
        double projected[3];
        for (int c = 0; c < 3; ++c) projected[c] = along * wall.normal[c];
        tangential_part(projected, ni, beta);
      } else {
        tangential_part(to_b, ni, beta);
      }
    }
    const double beta_len = vec3::norm(beta);
    const double limit = -beta_len * (beta_len + options.secant_offset);
    double sum = half_volume[i] * self_weight;
    for (std::uint32_t j : neighbors.within(i, rule.support)) {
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
