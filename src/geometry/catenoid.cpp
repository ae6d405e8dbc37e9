#include "geometry/catenoid.hpp"

#include <cmath>

#include "core/error.hpp"

namespace tfsph {

namespace {

// The minimiser of cosh(t)/t: t tanh t = 1, by Newton from t = 1.2 (quadratic convergence).
double critical_t() {
  double t = 1.2;
  for (int k = 0; k < 50; ++k) {
    const double f = t * std::tanh(t) - 1.0;
    const double c = std::cosh(t);
    const double df = std::tanh(t) + t / (c * c);
    const double step = f / df;
    t -= step;
    if (std::fabs(step) < 1e-16) break;
  }
  return t;
}

}  // namespace

double catenoid_laplace_limit() {
  const double t = critical_t();
  return t / std::cosh(t);  // d/(2R) = t/cosh t at the critical t, and d/D = d/(2R)
}

std::optional<double> catenoid_neck_radius(double rim_radius, double separation) {
  if (!(rim_radius > 0.0) || !(separation >= 0.0) || !std::isfinite(separation))
    throw Error("catenoid_neck_radius: needs rim radius > 0 and separation >= 0");
  if (separation == 0.0) return rim_radius;
  const double ratio = 2.0 * rim_radius / separation;  // cosh(t)/t must equal this
  const double t_star = critical_t();
  if (std::cosh(t_star) / t_star > ratio) return std::nullopt;
  // g(t) = cosh t − ratio·t is positive at t → 0 and <= 0 at t*: bisection on (0, t*].
  double lo = 0.0, hi = t_star;
  for (int k = 0; k < 200 && hi - lo > 1e-17 * t_star; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (std::cosh(mid) - ratio * mid > 0.0)
      lo = mid;
    else
      hi = mid;
  }
  const double t = 0.5 * (lo + hi);
  return separation / (2.0 * t);
}

double catenoid_radius(double neck_radius, double z) { return neck_radius * std::cosh(z / neck_radius); }

}  // namespace tfsph
