#include "film/edge_tension.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/local_frame.hpp"
#include "kernels/kernels2d.hpp"

namespace tfsph {

namespace {

// e_i and the unit direction of m_i (zero when m_i = 0).
double offset_at(size_t i, const double* x, const double* normal, const double* V, const double* h,
                 const NeighborList& nl, const FilmNeighborRule& rule, double direction[3]) {
  const double H = rule.support;
  const double* xi = &x[3 * i];
  const double* ni = &normal[3 * i];
  double c = V[i] / h[i] * kernels::quintic2d(0.0, H);
  double m[3] = {0.0, 0.0, 0.0};
  for (std::uint32_t j : nl.within(i, rule.support)) {
    if (!is_film_neighbor(rule, xi, ni, &x[3 * j], &normal[3 * j])) continue;
    const double r[3] = {x[3 * j] - xi[0], x[3 * j + 1] - xi[1], x[3 * j + 2] - xi[2]};
    double t[3];
    tangential_part(r, ni, t);
    const double w = V[j] / h[j] * kernels::quintic2d(std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]), H);
    c += w;
    for (int k = 0; k < 3; ++k) m[k] += w * t[k];
  }
  const double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  for (int k = 0; k < 3; ++k) direction[k] = len > 0.0 ? m[k] / len : 0.0;
  return c > 0.0 ? len / (c * H) : 0.0;
}

}  // namespace

double straight_edge_offset(double kernel_radius) {
  // Half lattice y >= 0 of unit spacing, the particle at the origin.
  const double H = kernel_radius;
  const long reach = static_cast<long>(std::ceil(H));
  double c = 0.0, my = 0.0;
  for (long iy = 0; iy <= reach; ++iy)
    for (long ix = -reach; ix <= reach; ++ix) {
      const double w = kernels::quintic2d(std::hypot(static_cast<double>(ix), static_cast<double>(iy)), H);
      c += w;
      my += w * static_cast<double>(iy);
    }
  return my / (c * H);
}

double edge_weight(double offset, double straight_edge_offset, double threshold) {
  return threshold < 1.0 ? std::clamp((offset / straight_edge_offset - threshold) / (1.0 - threshold), 0.0, 1.0)
                         : (offset >= straight_edge_offset ? 1.0 : 0.0);
}

void edge_offset(size_t n_owned, const double* x, const double* normal, const double* half_volume, const double* h,
                 const NeighborList& neighbors, const FilmNeighborRule& rule, double* offset) {
  for (size_t i = 0; i < n_owned; ++i) {
    double d[3];
    offset[i] = offset_at(i, x, normal, half_volume, h, neighbors, rule, d);
  }
}

void add_edge_tension(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                      const double* mass, const double* h, const double* gamma, const double* boundary,
                      const NeighborList& neighbors, const FilmNeighborRule& rule, double threshold,
                      double kernel_radius, double* acceleration) {
  const double e_edge = straight_edge_offset(kernel_radius);
  for (size_t i = 0; i < n_owned; ++i) {
    if (boundary[i] != 0.0) continue;
    double d[3];
    const double e = offset_at(i, x, normal, half_volume, h, neighbors, rule, d);
    const double w = edge_weight(e, e_edge, threshold);
    if (w == 0.0) continue;
    // a = 2γ ℓ w / (2m), ℓ = √(V/h).
    const double scale = gamma[i] * std::sqrt(half_volume[i] / h[i]) * w / mass[i];
    for (int k = 0; k < 3; ++k) acceleration[3 * i + k] += scale * d[k];
  }
}

}  // namespace tfsph
