#pragma once
// 3D SPH kernels for the bulk (codimension-0) solver. Truncated at the support radius H and
// normalised so that ∫ W dV = 1. r >= 0 is the 3D distance, H > 0 the support radius [m]; values
// are in 1/m³, derivatives dW/dr in 1/m⁴.
#include <numbers>

#include "kernels/quintic_spline.hpp"

namespace tfsph::kernels {

// Poly6 [Müller et al. 2003]: W = 315/(64 π H⁹) (H² − r²)³.
inline double poly6_3d(double r, double H) {
  if (r >= H) return 0.0;
  const double d = H * H - r * r;
  const double H3 = H * H * H;
  return 315.0 / (64.0 * std::numbers::pi * H3 * H3 * H3) * d * d * d;
}

// dW/dr of poly6_3d: −945 r/(32 π H⁹) (H² − r²)².
inline double poly6_3d_derivative(double r, double H) {
  if (r >= H) return 0.0;
  const double d = H * H - r * r;
  const double H3 = H * H * H;
  return -945.0 * r / (32.0 * std::numbers::pi * H3 * H3 * H3) * d * d;
}

// Spiky [Müller et al. 2003]: W = 15/(π H⁶) (H − r)³.
inline double spiky3d(double r, double H) {
  if (r >= H) return 0.0;
  const double d = H - r;
  const double H3 = H * H * H;
  return 15.0 / (std::numbers::pi * H3 * H3) * d * d * d;
}

// dW/dr of spiky3d: −45/(π H⁶) (H − r)².
inline double spiky3d_derivative(double r, double H) {
  if (r >= H) return 0.0;
  const double d = H - r;
  const double H3 = H * H * H;
  return -45.0 / (std::numbers::pi * H3 * H3) * d * d;
}

// Quintic spline with breakpoints H/3, 2H/3: W = 9/(40 π H³) [(3 − 3q)^5 − 6 (2 − 3q)^5 + 15 (1 − 3q)^5].
// (The textbook σ = 1/(120 π h³) with h = H/3 gives 27/120 = 9/40; the authors' code writes
// 81/(359 π), 0.3% too large.)
inline double quintic3d(double r, double H) {
  return 9.0 / (40.0 * std::numbers::pi * H * H * H) * detail::quintic_spline(r, H);
}

// dW/dr of quintic3d (<= 0).
inline double quintic3d_derivative(double r, double H) {
  // d/dr of (k − 3r/H)^5 is −15/H (k − 3r/H)^4.
  return -15.0 / H * 9.0 / (40.0 * std::numbers::pi * H * H * H) * detail::quintic_spline_fourth_powers(r, H);
}

}  // namespace tfsph::kernels
