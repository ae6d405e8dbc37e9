#pragma once
// Kernels of the bulk solver, all with support radius H (zero for r >= H):
//   cubic_spline3d  the M4 cubic B-spline (h = H/2), for density and the colour-field normal;
//   spiky           kernels/kernels3d.hpp, for the pressure gradient (no vanishing gradient at r → 0);
//   akinci_cohesion C(r) of Akinci et al. 2013, eq. (2), for the cohesion force.
// Values in 1/m³, derivatives dW/dr in 1/m⁴.
#include <numbers>

#include "kernels/kernels3d.hpp"

namespace tfsph::bulk {

// M4 cubic spline, σ = 8/(π H³): W = σ (1 − 6q² + 6q³) for q = r/H < 1/2, 2σ (1 − q)³ below 1.
inline double cubic_spline3d(double r, double H) {
  if (r >= H) return 0.0;
  const double q = r / H;
  const double sigma = 8.0 / (std::numbers::pi * H * H * H);
  if (q < 0.5) return sigma * (1.0 - 6.0 * q * q + 6.0 * q * q * q);
  const double d = 1.0 - q;
  return 2.0 * sigma * d * d * d;
}

// dW/dr of cubic_spline3d (<= 0).
inline double cubic_spline3d_derivative(double r, double H) {
  if (r >= H) return 0.0;
  const double q = r / H;
  const double sigma = 8.0 / (std::numbers::pi * H * H * H);
  if (q < 0.5) return sigma / H * (-12.0 * q + 18.0 * q * q);
  const double d = 1.0 - q;
  return -6.0 * sigma / H * d * d;
}

// The same kernels with their constants computed once for a support H, for the hot loops
// (the values agree with the functions above to rounding).
struct BulkKernelTable {
  explicit BulkKernelTable(double H)
      : H(H), inv_H(1.0 / H), sigma(8.0 / (std::numbers::pi * H * H * H)), sigma_over_H(sigma / H),
        spiky_gradient(-45.0 / (std::numbers::pi * H * H * H * H * H * H)),
        cohesion_factor(32.0 / (std::numbers::pi * H * H * H * H * H * H * H * H * H)), cohesion_offset(H * H * H * H * H * H / 64.0) {}
  double H, inv_H, sigma, sigma_over_H, spiky_gradient, cohesion_factor, cohesion_offset;

  // r < H is the caller's test.
  double cubic(double r) const {
    const double q = r * inv_H;
    if (q < 0.5) return sigma * (1.0 - 6.0 * q * q + 6.0 * q * q * q);
    const double d = 1.0 - q;
    return 2.0 * sigma * d * d * d;
  }
  double cubic_derivative(double r) const {
    const double q = r * inv_H;
    if (q < 0.5) return sigma_over_H * (-12.0 * q + 18.0 * q * q);
    const double d = 1.0 - q;
    return -6.0 * sigma_over_H * d * d;
  }
  double spiky_derivative(double r) const {
    const double d = H - r;
    return spiky_gradient * d * d;
  }
  double cohesion(double r) const {
    const double d = H - r;
    const double p = d * d * d * r * r * r;
    return 2.0 * r > H ? cohesion_factor * p : cohesion_factor * (2.0 * p - cohesion_offset);
  }
};

// Akinci cohesion spline: C = 32/(π H⁹) · { (H − r)³ r³ for H/2 < r < H; 2(H − r)³ r³ − H⁶/64 for
// 0 < r <= H/2 }. Positive (attractive) beyond about 0.2 H, repulsive closer. The −H⁶/64 belongs
// inside the 32/(π H⁹) factor (the authors' code puts it outside, reference-code.md §1.15).
inline double akinci_cohesion(double r, double H) {
  if (r >= H || r <= 0.0) return 0.0;
  const double d = H - r;
  const double p = d * d * d * r * r * r;
  const double H3 = H * H * H;
  const double factor = 32.0 / (std::numbers::pi * H3 * H3 * H3);
  if (2.0 * r > H) return factor * p;
  return factor * (2.0 * p - H3 * H3 / 64.0);
}

// ∫₀¹ s⁴ c(s) ds for the unit cohesion spline c(s) = C(sH)·πH³/32: exactly 21/28160.
inline constexpr double kCohesionFourthMoment = 21.0 / 28160.0;

// Akinci's coefficient γ_A [N·m³/kg²] that gives the physical surface tension γ [N/m] for the pair
// force F_ij = −γ_A m_i m_j C(r) r̂_ij in a fluid of density ρ0, by the Kirkwood–Buff sum for a sharp
// interface, γ = (π/8) n² ∫ r⁴ F(r) dr with n = ρ0/m: γ_A = γ / (4 ρ0² H² J), J = kCohesionFourthMoment.
inline double akinci_gamma_from_surface_tension(double gamma, double rho0, double H) {
  return gamma / (4.0 * rho0 * rho0 * H * H * kCohesionFourthMoment);
}

}  // namespace tfsph::bulk
