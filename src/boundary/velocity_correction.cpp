#include "boundary/velocity_correction.hpp"

#include <cmath>

namespace tfsph {

bool correct_wall_velocity(const std::vector<ImplicitSolid>& solids, const double* x, double new_time, double dt,
                           double margin, double* u) {
  if (solids.empty()) return false;
  int k = -1;
  const SolidDistance d = nearest_solid(solids, x, new_time, &k);
  // No solid named, or a non-finite distance (x not finite): nothing sensible to correct against.
  if (k < 0 || static_cast<size_t>(k) >= solids.size() || !std::isfinite(d.phi)) return false;
  const double* n = d.normal;
  const double* vw = solids[static_cast<size_t>(k)].velocity.data();
  bool changed = false;
  if (d.phi < margin) {
    const double w = (u[0] - vw[0]) * n[0] + (u[1] - vw[1]) * n[1] + (u[2] - vw[2]) * n[2];
    if (w < 0.0) {
      for (int c = 0; c < 3; ++c) u[c] -= w * n[c];
      changed = true;
    }
  }
  const double predicted[3] = {x[0] + u[0] * dt, x[1] + u[1] * dt, x[2] + u[2] * dt};
  const SolidDistance p = solid_distance(solids[static_cast<size_t>(k)], predicted, new_time);
  if (p.phi < 0.0) {
    const double un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
    const double target = (margin - d.phi) / dt;
    for (int c = 0; c < 3; ++c) u[c] += (target - un) * n[c];
    changed = true;
  }
  return changed;
}

size_t correct_wall_velocities(const std::vector<ImplicitSolid>& solids, size_t n, const double* x,
                               const double* skip, double new_time, double dt, double margin, double* u) {
  if (solids.empty()) return 0;
  size_t count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (skip && skip[i] != 0.0) continue;
    if (correct_wall_velocity(solids, &x[3 * i], new_time, dt, margin, &u[3 * i])) ++count;
  }
  return count;
}

}  // namespace tfsph
