#pragma once
// Time-step limits of the bulk solver (all in seconds; a zero coefficient gives +inf):
//   sound            C H / (c + max |u|)          (CFL on the numerical sound speed and the flow)
//   viscous          0.125 (H/2)² ρ0/μ           (Morris et al. 1997, h = H/2 for the cubic spline)
//   surface tension  √(ρ0 Δx³ / (2π γ))          (Brackbill et al. 1992, capillary waves at Δx)

namespace tfsph {

struct BulkParams;

struct BulkTimeStepLimits {
  double sound = 0.0, viscous = 0.0, surface_tension = 0.0;
  double dt() const;
};

BulkTimeStepLimits bulk_time_step_limits(const BulkParams& params, double spacing, double max_speed);

}  // namespace tfsph
