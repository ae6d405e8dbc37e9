#include "film/film_operators.hpp"

#include <algorithm>
#include <cmath>

namespace tfsph {

void symmetric_gradient(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                        const double* h, const double* f, const NeighborList& neighbors, const FilmNeighborRule& rule,
                        double* out) {
  const double H = rule.support;
  for (size_t i = 0; i < n_owned; ++i) {
    const double qi = f[i] / (h[i] * h[i]);
    double g[3] = {0.0, 0.0, 0.0};
    FilmPair pair;
    for (std::uint32_t j : neighbors.of(i)) {
      if (!film_pair(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j], pair)) continue;
      double grad[3];
      spiky_gradient(pair, H, grad);
      const double c = half_volume[j] * (qi + f[j] / (h[j] * h[j]));
      for (int k = 0; k < 3; ++k) g[k] += c * grad[k];
    }
    for (int k = 0; k < 3; ++k) out[3 * i + k] = h[i] * g[k];
  }
}

void difference_gradient(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                         const double* h, const double* f, const NeighborList& neighbors, const FilmNeighborRule& rule,
                         double* out) {
  const double H = rule.support;
  for (size_t i = 0; i < n_owned; ++i) {
    double g[3] = {0.0, 0.0, 0.0};
    FilmPair pair;
    for (std::uint32_t j : neighbors.of(i)) {
      if (!film_pair(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j], pair)) continue;
      double grad[3];
      spiky_gradient(pair, H, grad);
      const double c = half_volume[j] / h[j] * (f[j] - f[i]);
      for (int k = 0; k < 3; ++k) g[k] += c * grad[k];
    }
    for (int k = 0; k < 3; ++k) out[3 * i + k] = g[k];
  }
}

namespace {

// Unit tangential part of r with respect to n; false when it is (numerically) zero.
bool unit_tangent(const double r[3], const double n[3], double e[3]) {
  tangential_part(r, n, e);
  const double len = vec3::norm(e);
  if (!(len > 1e-12 * vec3::norm(r))) return false;
  for (int k = 0; k < 3; ++k) e[k] /= len;
  return true;
}

}  // namespace

void nominal_velocity_difference(const double* xi, const double* ni, const double* ui, const double* xj,
                                 const double* nj, const double* uj, double out[3]) {
  double r[3];
  vec3::sub(xi, xj, r);
  double e1i[3], e1j[3];
  if (!unit_tangent(r, ni, e1i) || !unit_tangent(r, nj, e1j)) {
    out[0] = out[1] = out[2] = 0.0;
    return;
  }
  double e2i[3], e2j[3];
  vec3::cross(ni, e1i, e2i);  // eq. (15) with ñ_i = n_i
  vec3::cross(nj, e1j, e2j);
  // Eqs. (16)–(17): coordinates of u_j in j's frame minus those of u_i in i's frame, on i's axes.
  const double du = vec3::dot(uj, e1j) - vec3::dot(ui, e1i);
  const double dv = vec3::dot(uj, e2j) - vec3::dot(ui, e2i);
  for (int k = 0; k < 3; ++k) out[k] = du * e1i[k] + dv * e2i[k];
}

void surface_divergence(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                        const double* h, const double* velocity, const NeighborList& neighbors,
                        const FilmNeighborRule& rule, double* divergence, const double* boundary) {
  const double H = rule.support;
  for (size_t i = 0; i < n_owned; ++i) {
    const double* ui = &velocity[3 * i];
    double sum = 0.0;
    FilmPair pair;
    for (std::uint32_t j : neighbors.of(i)) {
      if (!film_pair(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j], pair)) continue;
      // ∇_s W_ij = W'(r~) ẽ1^i with ẽ1^i = r~_ij/|r~_ij|, so ũ_ij·∇_s W_ij needs only the ẽ1
      // coordinate of ũ_ij (eq. 17): (u_j·ẽ1^j − u_i·ẽ1^i) W'. The same value as
      // nominal_velocity_difference(...)·spiky_gradient(...), without the ẽ2 axes.
      double e1j[3];
      if (!(pair.rt_len > 0.0) || !unit_tangent(pair.r, &normal[3 * j], e1j)) continue;
      const double u_along = (vec3::dot(&velocity[3 * j], e1j) - vec3::dot(ui, pair.rt) / pair.rt_len);
      const double area_j = (boundary && boundary[j] != 0.0) ? half_volume[i] / h[i] : half_volume[j] / h[j];
      sum += area_j * u_along * kernels::spiky2d_derivative(pair.rt_len, H);
    }
    divergence[i] = sum;
  }
}

void surface_laplacian(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                       const double* h, const double* f, const NeighborList& neighbors, const FilmNeighborRule& rule,
                       double* laplacian, const double* skip) {
  const double H = rule.support;
  for (size_t i = 0; i < n_owned; ++i) {
    double sum = 0.0;
    FilmPair pair;
    if (skip && skip[i] != 0.0) {
      laplacian[i] = 0.0;
      continue;
    }
    for (std::uint32_t j : neighbors.of(i)) {
      if (skip && skip[j] != 0.0) continue;
      if (!film_pair(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j], pair)) continue;
      sum += half_volume[j] / h[j] * (f[j] - f[i]) * laplacian_weight(pair.rt_len, H);
    }
    laplacian[i] = sum;
  }
}

double laplacian_stiffness(size_t n_owned, const double* x, const double* normal, const double* half_volume,
                           const double* h, const NeighborList& neighbors, const FilmNeighborRule& rule) {
  const double H = rule.support;
  double largest = 0.0;
  for (size_t i = 0; i < n_owned; ++i) {
    double sum = 0.0;
    FilmPair pair;
    for (std::uint32_t j : neighbors.of(i)) {
      if (!film_pair(rule, &x[3 * i], &normal[3 * i], &x[3 * j], &normal[3 * j], pair)) continue;
      sum += half_volume[j] / h[j] * laplacian_weight(pair.rt_len, H);
    }
    largest = std::max(largest, sum);
  }
  return largest;
}

}  // namespace tfsph
