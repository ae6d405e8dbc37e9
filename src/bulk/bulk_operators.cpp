#include "bulk/bulk_operators.hpp"

#include <algorithm>
#include <cmath>

#include "bulk/bulk_kernels.hpp"

namespace tfsph {

void compute_bulk_density(size_t n, const double* x, const double* mass, const NeighborList& neighbors, double H,
                          double* density) {
  const double H2 = H * H;
  const bulk::BulkKernelTable kernel(H);
  const double w0 = kernel.sigma;
  for (size_t i = 0; i < n; ++i) {
    const double* xi = &x[3 * i];
    double rho = mass[i] * w0;
    for (std::uint32_t j : neighbors.of(i)) {
      const double dx = xi[0] - x[3 * j], dy = xi[1] - x[3 * j + 1], dz = xi[2] - x[3 * j + 2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (!(r2 < H2)) continue;
      rho += mass[j] * kernel.cubic(std::sqrt(r2));
    }
    density[i] = rho;
  }
}

void compute_bulk_pressure(size_t n, const double* density, const BulkParams& params, double* pressure) {
  const double rho0 = params.density, c2 = params.sound_speed * params.sound_speed;
  for (size_t i = 0; i < n; ++i) {
    const double ratio = density[i] / rho0;
    double p;
    if (params.state_equation == StateEquation::kLinear) {
      p = rho0 * c2 * (ratio - 1.0);  // eq. (18), α_p = ρ0 c²
    } else {
      const double k = params.tait_exponent;
      p = rho0 * c2 / k * (std::pow(ratio, k) - 1.0);
    }
    if (params.clamp_negative_pressure) p = std::max(p, 0.0);
    // τ = 1 changes nothing (ρ/ρ0 − 1 >= −1 exactly, so the linear p >= −ρ0c²; Tait's >= −ρ0c²/k).
    p = std::max(p, -params.tensile_pressure_limit * rho0 * c2);
    pressure[i] = p;
  }
}

void compute_bulk_normals(size_t n, const double* x, const double* mass, const double* density,
                          const NeighborList& neighbors, double H, double* normal) {
  const double H2 = H * H;
  const bulk::BulkKernelTable kernel(H);
  for (size_t i = 0; i < n; ++i) {
    const double* xi = &x[3 * i];
    double s[3] = {0.0, 0.0, 0.0};
    for (std::uint32_t j : neighbors.of(i)) {
      const double d[3] = {xi[0] - x[3 * j], xi[1] - x[3 * j + 1], xi[2] - x[3 * j + 2]};
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (!(r2 < H2) || r2 == 0.0) continue;
      const double r = std::sqrt(r2);
      // (m_j/ρ_j) W'(r)/r (x_i − x_j): W' < 0, so this points from i to j.
      const double f = mass[j] / density[j] * kernel.cubic_derivative(r) / r;
      for (int k = 0; k < 3; ++k) s[k] += f * d[k];
    }
    for (int k = 0; k < 3; ++k) normal[3 * i + k] = H * s[k];
  }
}

void add_bulk_forces(const BulkForceInput& in, unsigned terms, double* acceleration) {
  const double H = in.H, H2 = H * H, eta2 = 0.01 * H2, H3 = H2 * H;
  const bulk::BulkKernelTable kernel(H);
  const bool pressure = (terms & kBulkPressureForce) != 0;
  const bool viscous = (terms & kBulkViscousForce) != 0 && in.viscosity != 0.0;
  const bool cohesion = (terms & kBulkCohesionForce) != 0 && in.gamma_akinci != 0.0;
  const bool curvature = (terms & kBulkCurvatureForce) != 0 && in.gamma_akinci != 0.0 && in.curvature_weight != 0.0;
  const double* x = in.x;
  const double* m = in.mass;
  const double* rho = in.density;
  const double two_mu = 2.0 * in.viscosity;
  const double curvature_coefficient = in.gamma_akinci * in.curvature_weight / H3;
  for (size_t i = 0; i < in.n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double pi_term = pressure ? in.pressure[i] / (rho[i] * rho[i]) : 0.0;
    double a[3] = {0.0, 0.0, 0.0};
    for (std::uint32_t j : in.neighbors->of(i)) {
      const double d[3] = {xi[0] - x[3 * j], xi[1] - x[3 * j + 1], xi[2] - x[3 * j + 2]};
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (!(r2 < H2) || r2 == 0.0) continue;
      const double r = std::sqrt(r2);
      double radial = 0.0;  // coefficient of (x_i − x_j)
      if (pressure) {
        const double pj_term = in.pressure[j] / (rho[j] * rho[j]);
        radial -= m[j] * (pi_term + pj_term) * kernel.spiky_derivative(r) / r;
      }
      if (cohesion || curvature) {
        const double K = 2.0 * in.rest_density / (rho[i] + rho[j]);
        if (cohesion) radial -= K * in.gamma_akinci * m[j] * kernel.cohesion(r) / r;
        if (curvature) {
          const double c = K * curvature_coefficient * m[j];
          for (int k = 0; k < 3; ++k) a[k] -= c * (in.normal[3 * i + k] - in.normal[3 * j + k]);
        }
      }
      for (int k = 0; k < 3; ++k) a[k] += radial * d[k];
      if (viscous) {
        const double c = m[j] * two_mu / (rho[i] * rho[j]) * r * kernel.cubic_derivative(r) / (r2 + eta2);
        for (int k = 0; k < 3; ++k) a[k] += c * (in.velocity[3 * i + k] - in.velocity[3 * j + k]);
      }
    }
    for (int k = 0; k < 3; ++k) acceleration[3 * i + k] += a[k];
  }
}

void compute_cohesion_virial_pressure(size_t n, const double* x, const double* mass, const double* density,
                                      const NeighborList& neighbors, double H, double rest_density, double gamma_akinci,
                                      double* pressure) {
  const double H2 = H * H;
  for (size_t i = 0; i < n; ++i) {
    const double* xi = &x[3 * i];
    double sum = 0.0;
    for (std::uint32_t j : neighbors.of(i)) {
      const double dx = xi[0] - x[3 * j], dy = xi[1] - x[3 * j + 1], dz = xi[2] - x[3 * j + 2];
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (!(r2 < H2) || r2 == 0.0) continue;
      const double r = std::sqrt(r2);
      const double K = 2.0 * rest_density / (density[i] + density[j]);
      sum += K * mass[j] * bulk::akinci_cohesion(r, H) * r;
    }
    pressure[i] = -density[i] / 6.0 * gamma_akinci * sum;
  }
}

void add_bulk_gravity(size_t n, const double* gravity, double* acceleration) {
  if (gravity[0] == 0.0 && gravity[1] == 0.0 && gravity[2] == 0.0) return;
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) acceleration[3 * i + k] += gravity[k];
}

}  // namespace tfsph
