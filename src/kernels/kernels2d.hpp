#pragma once
// 2D SPH kernels for the film's tangent plane (paper §6.2, decisions.md item 4). Every kernel is
// truncated at the support radius H (W = 0 for r >= H) and normalised so that ∫ W dA = 1 over the
// plane. Arguments: r >= 0 is the tangential distance |r~_ij|, H > 0 the support radius [m];
// values are in 1/m², derivatives dW/dr in 1/m³.
#include <numbers>

#include "kernels/quintic_spline.hpp"

namespace tfsph::kernels {

// The paper's "fourth-order spline" [Tartakovsky and Meakin 2005] used for the numerical height
// (eq. 11): the 3-piece quintic spline with breakpoints H/3 and 2H/3,
// W = 63/(478 π H²) [(3 − 3q)^5 − 6 (2 − 3q)^5 + 15 (1 − 3q)^5], q = r/H, each bracket only where
// positive. 63/478 = 9·7/478 since the textbook form has smoothing length H/3 and σ = 7/(478π).
inline double quintic2d(double r, double H) {
  return 63.0 / (478.0 * std::numbers::pi * H * H) * detail::quintic_spline(r, H);
}

// dW/dr of quintic2d (<= 0).
inline double quintic2d_derivative(double r, double H) {
  // d/dr of (k − 3r/H)^5 is −15/H (k − 3r/H)^4.
  return -15.0 / H * 63.0 / (478.0 * std::numbers::pi * H * H) * detail::quintic_spline_fourth_powers(r, H);
}

// Spiky kernel [Müller et al. 2003], 2D form: W = 10/(π H⁵) (H − r)³. Used for gradients,
// divergence, Laplacians and the curvature (eq. 21); its gradient does not vanish at r → 0, which
// avoids particle clustering.
inline double spiky2d(double r, double H) {
  if (r >= H) return 0.0;
  const double d = H - r;
  return 10.0 / (std::numbers::pi * H * H * H * H * H) * d * d * d;
}

// dW/dr of spiky2d: −30/(π H⁵) (H − r)² (<= 0; −30/(π H³) at r = 0).
inline double spiky2d_derivative(double r, double H) {
  if (r >= H) return 0.0;
  const double d = H - r;
  return -30.0 / (std::numbers::pi * H * H * H * H * H) * d * d;
}

// Poly6, 2D form: W = 4/(π H⁸) (H² − r²)³.
inline double poly6_2d(double r, double H) {
  if (r >= H) return 0.0;
  const double d = H * H - r * r;
  const double H4 = H * H * H * H;
  return 4.0 / (std::numbers::pi * H4 * H4) * d * d * d;
}

// dW/dr of poly6_2d: −24 r/(π H⁸) (H² − r²)².
inline double poly6_2d_derivative(double r, double H) {
  if (r >= H) return 0.0;
  const double d = H * H - r * r;
  const double H4 = H * H * H * H;
  return -24.0 * r / (std::numbers::pi * H4 * H4) * d * d;
}

}  // namespace tfsph::kernels
