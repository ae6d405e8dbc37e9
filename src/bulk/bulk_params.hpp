#pragma once
// Physical parameters of the bulk (volumetric, §7.1) solver, SI units. Filled from the deck keys
// bulk.* by bulk_params_from_deck, or directly by tests.
//
// State equation (bulk.state_equation):
//   linear  p = α_p (ρ/ρ0 − 1), the paper's eq. (18), with α_p = ρ0 c²;
//   tait    p = B ((ρ/ρ0)^k − 1), B = ρ0 c²/k, k = bulk.tait_exponent (dimensionless, 7 for water).
// c (bulk.sound_speed) is a numerical sound speed: take it >= 10× the largest flow speed and with
// ρ0c² >= 50× the cohesive pressure 8 s γ/H (docs/validation/bulk.md), so the
// density varies by about 1% (weakly compressible SPH). Negative pressures are clamped to zero by
// default (free surfaces have a density deficit; a tensile pressure there clumps particles);
// unclamped, bulk.tensile_pressure_limit τ bounds the tension at −τ ρ0c².
//
// Viscosity is the physical dynamic viscosity μ [Pa·s] in Morris et al.'s (1997) laminar form.
//
// Surface tension γ [N/m] is Akinci et al. (2013): cohesion F_ij = −γ_A m_i m_j C(r) r̂ plus the
// curvature term F_ij = −γ_A w_c (m_i m_j/H³)(n_i − n_j), both times K_ij = 2ρ0/(ρ_i + ρ_j). Akinci's
// coefficient γ_A relates to γ only by calibration: γ_A = s · γ / (4 ρ0² H² J), the Kirkwood–Buff
// value of the cohesion alone (bulk_kernels.hpp) times s = bulk.surface_tension_calibration. The
// defaults w_c = 0.005, s = 0.49 give the Laplace pressure 2γ/R within 5% for H = 2.3 Δx and
// drops of R/H >= 3 (docs/validation/bulk.md has the calibration runs).
#include <array>

namespace tfsph {

class Deck;

enum class StateEquation { kLinear, kTait };

struct BulkParams {
  double density = 1000.0;               // ρ0 [kg/m³]
  double sound_speed = 10.0;             // c [m/s]
  StateEquation state_equation = StateEquation::kLinear;
  double tait_exponent = 7.0;            // k (dimensionless)
  bool clamp_negative_pressure = true;
  // τ (dimensionless, a fraction of the stiffness ρ0c²): without the clamp, tension is limited
  // to p >= −τ ρ0c². 1 is no limit (the linear law's own floor is −ρ0c², Tait's −ρ0c²/k); a
  // torn sheet one particle thick tears into threads at 0.1–0.2 (docs/validation/rupture.md).
  double tensile_pressure_limit = 1.0;
  double viscosity = 1e-3;               // μ [Pa·s]
  double surface_tension = 0.072;        // γ [N/m]
  double surface_tension_calibration = 0.49; // s (dimensionless), see above
  double curvature_weight = 0.005;       // w_c (dimensionless), Akinci's curvature term
  double adhesion = 0.0;                 // Akinci adhesion β (dimensionless, relative to γ_A) to the solids (bulk_adhesion.hpp)
  double kernel_radius = 2.3;            // support H in particle spacings
  std::array<double, 3> gravity{0.0, 0.0, 0.0};  // m/s²
  double cfl = 0.1;                      // C of the time-step rule (run.cfl)
  double max_speed = 100.0;              // [m/s], faster particles stop the run (run.max_speed)
};

// Read the bulk.* keys (and run.cfl, run.max_speed) of a validated deck.
BulkParams bulk_params_from_deck(const Deck& deck);

// Check ranges; throws tfsph::Error naming the offending parameter.
void validate_bulk_params(const BulkParams& params);

}  // namespace tfsph
