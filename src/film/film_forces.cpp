#include "film/film_forces.hpp"

#include <cmath>
#include <numbers>

#include "film/film_forces_blocks.hpp"
#include "film/film_operators.hpp"
#include "geometry/vec3.hpp"
#include "kernels/kernels2d.hpp"

namespace tfsph {

void add_tangential_forces(const FilmForceInput& in, unsigned terms, double* acceleration) {
  if (terms == 0) return;
  const bool pressure = terms & kPressureForce, marangoni = terms & kMarangoniForce;
  const bool viscous = (terms & kViscousForce) && in.viscosity != 0.0;
  const bool vortical = (terms & kVorticityForce) && in.vorticity_confinement != 0.0;
  const double H = in.rule.support;
  const double* x = in.x;
  const double* n = in.normal;
  const double* V = in.half_volume;
  const double* h = in.h;
  // The blocks know no near-wall forms: with solids the scalar loop takes every candidate.
  const bool blocks = tangential_force_blocks_available() && in.boundary == nullptr;
  for (size_t i = 0; i < in.n_owned; ++i) {
    const double qi = pressure ? in.pressure[i] / (h[i] * h[i]) : 0.0;
    const double area_i = V[i] / h[i];
    const bool walls = in.boundary != nullptr;
    const bool difference_pressure = walls && in.near_wall_difference && in.boundary[i] == 0.0 &&
                                     in.wall_distance[i] < in.near_wall_distance;
    // The first candidates four at a time where the CPU allows (film_forces_blocks.hpp: the
    // same sums, bit for bit), the rest one by one.
    TangentialForceSums sums;
    std::span<const std::uint32_t> list = in.neighbors->within(i, in.rule.support);
    if (blocks) list = list.subspan(tangential_force_blocks(in, i, pressure, marangoni, viscous, vortical, list, sums));
    double* f_pressure = sums.pressure;
    double* grad_gamma = sums.grad_gamma;
    double* f_viscous = sums.viscous;
    double* a_vortex = sums.vortex;
    FilmPair pair;
    for (std::uint32_t j : list) {
      if (!film_pair(in.rule, &x[3 * i], &n[3 * i], &x[3 * j], &n[3 * j], pair)) continue;
      double grad[3];
      spiky_gradient(pair, H, grad);
      const bool rim_j = walls && in.boundary[j] != 0.0;
      const double area_j = rim_j ? area_i : V[j] / h[j];
      const double h_pair = rim_j ? h[i] : 0.5 * (h[i] + h[j]);
      // With solids, rim neighbours stay out of the pressure sum in either form: their p comes
      // from a half neighbourhood's h, and a rim takes no force to balance the pair.
      if (pressure && !rim_j) {
        if (difference_pressure) {
          const double c = V[i] * area_j * (in.pressure[j] - in.pressure[i]);
          for (int k = 0; k < 3; ++k) f_pressure[k] -= c * grad[k];
        } else {
          // Symmetric in (i, j) operation by operation: the pair forces cancel exactly between
          // two particles that both use this form (not across the near-wall difference form).
          const double c = (V[i] * V[j]) * h_pair * (qi + in.pressure[j] / (h[j] * h[j]));
          for (int k = 0; k < 3; ++k) f_pressure[k] -= c * grad[k];
        }
      }
      if (marangoni) {
        const double c = area_j * (in.gamma[j] - in.gamma[i]);
        for (int k = 0; k < 3; ++k) grad_gamma[k] += c * grad[k];
      }
      if (viscous) {
        double du[3];
        vec3::sub(&in.velocity[3 * j], &in.velocity[3 * i], du);
        tangential_part(du, &n[3 * i], du);
        const double c = (area_i * area_j) * h_pair * laplacian_weight(pair.rt_len, H);
        for (int k = 0; k < 3; ++k) f_viscous[k] += c * du[k];
      }
      if (vortical) {
        const double zeta = in.vorticity[j];
        double turn[3];
        vec3::cross(&n[3 * i], pair.rt, turn);
        const double c = area_j * kernels::quintic2d(pair.rt_len, H) * zeta * std::fabs(zeta);
        for (int k = 0; k < 3; ++k) a_vortex[k] += c * turn[k];
      }
    }
    const double inv_m = 1.0 / in.mass[i];
    for (int k = 0; k < 3; ++k) {
      double a = 0.0;
      if (pressure) a += f_pressure[k] * inv_m;
      if (marangoni) a += area_i * grad_gamma[k] * inv_m;
      if (viscous) a += in.viscosity * f_viscous[k] * inv_m;
      if (vortical) a += in.vorticity_confinement * a_vortex[k];
      acceleration[3 * i + k] += a;
    }
  }
}

void add_capillary_force(size_t n_owned, const double* normal, const double* half_volume, const double* mass,
                         const double* h, const double* gamma, const double* two_kappa_c, double* acceleration) {
  for (size_t i = 0; i < n_owned; ++i) {
    // f = (2γV/h) κ_c n = (γV/h)(2κ_c) n.
    const double a = gamma[i] * half_volume[i] / h[i] * two_kappa_c[i] / mass[i];
    for (int k = 0; k < 3; ++k) acceleration[3 * i + k] += a * normal[3 * i + k];
  }
}

void add_gravity(size_t n_owned, const std::array<double, 3>& gravity, double* acceleration) {
  if (gravity[0] == 0.0 && gravity[1] == 0.0 && gravity[2] == 0.0) return;
  for (size_t i = 0; i < n_owned; ++i)
    for (int k = 0; k < 3; ++k) acceleration[3 * i + k] += gravity[static_cast<size_t>(k)];
}

void add_impulses(size_t n_owned, const double* x, const double* normal, const std::vector<FilmImpulse>& impulses,
                  double time, double* acceleration) {
  for (const FilmImpulse& im : impulses) {
    if (!(time >= im.start && time < im.end)) continue;
    double d[3] = {im.direction[0], im.direction[1], im.direction[2]};
    const bool along_normal = vec3::normalize(d) == 0.0;
    const double r2 = im.radius * im.radius;
    for (size_t i = 0; i < n_owned; ++i) {
      double e[3];
      vec3::sub(&x[3 * i], im.center.data(), e);
      if (!(vec3::dot(e, e) < r2)) continue;
      for (int k = 0; k < 3; ++k)
        acceleration[3 * i + k] += im.acceleration * (along_normal ? -normal[3 * i + k] : d[k]);
    }
  }
}

void add_periodic_force(size_t n_owned, double amplitude, double period, double time, double* acceleration) {
  if (amplitude == 0.0) return;
  const double alpha = 2.0 * std::numbers::pi * time / period;
  const double a[3] = {amplitude * std::cos(alpha), amplitude * (std::sin(alpha) + std::cos(2.0 * alpha)),
                       amplitude * std::sin(2.0 * alpha)};
  for (size_t i = 0; i < n_owned; ++i)
    for (int k = 0; k < 3; ++k) acceleration[3 * i + k] += a[k];
}

}  // namespace tfsph
