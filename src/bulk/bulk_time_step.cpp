#include "bulk/bulk_time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "bulk/bulk_params.hpp"

namespace tfsph {

double BulkTimeStepLimits::dt() const { return std::min({sound, viscous, surface_tension}); }

BulkTimeStepLimits bulk_time_step_limits(const BulkParams& p, double spacing, double max_speed) {
  const double inf = std::numeric_limits<double>::infinity();
  const double H = p.kernel_radius * spacing;
  BulkTimeStepLimits l;
  l.sound = p.cfl * H / (p.sound_speed + max_speed);
  l.viscous = p.viscosity > 0.0 ? 0.125 * 0.25 * H * H * p.density / p.viscosity : inf;
  l.surface_tension = p.surface_tension > 0.0
                          ? std::sqrt(p.density * spacing * spacing * spacing / (2.0 * std::numbers::pi * p.surface_tension))
                          : inf;
  return l;
}

}  // namespace tfsph
