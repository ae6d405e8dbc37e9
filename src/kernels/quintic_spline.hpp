#pragma once
// The unnormalised 3-piece quintic spline shared by the 2D and 3D kernels (breakpoints H/3 and
// 2H/3, q = r/H): S(q) = (3 − 3q)^5 − 6 (2 − 3q)^5 + 15 (1 − 3q)^5, each bracket only where
// positive, and the fourth-power sum D(q) whose multiple −15/H · D is dS/dr. Zero for r >= H
// (r is tested, not 3r/H, which can round below 3 at r = H).
namespace tfsph::kernels::detail {

inline double quintic_spline(double r, double H) {
  if (r >= H) return 0.0;
  const double s = 3.0 * r / H;
  const double a = 3.0 - s, b = 2.0 - s, c = 1.0 - s;
  double w = a * a * a * a * a;
  if (b > 0.0) w -= 6.0 * (b * b * b * b * b);
  if (c > 0.0) w += 15.0 * (c * c * c * c * c);
  return w;
}

inline double quintic_spline_fourth_powers(double r, double H) {
  if (r >= H) return 0.0;
  const double s = 3.0 * r / H;
  const double a = 3.0 - s, b = 2.0 - s, c = 1.0 - s;
  double d = a * a * a * a;
  if (b > 0.0) d -= 6.0 * (b * b * b * b);
  if (c > 0.0) d += 15.0 * (c * c * c * c);
  return d;
}

}  // namespace tfsph::kernels::detail
