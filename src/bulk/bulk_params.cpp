#include "bulk/bulk_params.hpp"

#include <cmath>
#include <string>

#include "config/deck.hpp"
#include "core/error.hpp"

namespace tfsph {

BulkParams bulk_params_from_deck(const Deck& deck) {
  BulkParams p;
  p.density = deck.real("bulk.density");
  p.sound_speed = deck.real("bulk.sound_speed");
  p.state_equation = deck.string("bulk.state_equation") == "tait" ? StateEquation::kTait : StateEquation::kLinear;
  p.tait_exponent = deck.real("bulk.tait_exponent");
  p.clamp_negative_pressure = deck.boolean("bulk.clamp_negative_pressure");
  p.tensile_pressure_limit = deck.real("bulk.tensile_pressure_limit");  // < 1 needs the clamp off (a deck rule)
  p.viscosity = deck.real("bulk.viscosity");
  p.surface_tension = deck.real("bulk.surface_tension");
  p.surface_tension_calibration = deck.real("bulk.surface_tension_calibration");
  p.curvature_weight = deck.real("bulk.curvature_weight");
  p.adhesion = deck.real("bulk.adhesion");
  p.kernel_radius = deck.real("bulk.kernel_radius");
  p.gravity = deck.vector3("bulk.gravity");
  p.cfl = deck.real("run.cfl");
  p.max_speed = deck.real("run.max_speed");
  // Akinci's adhesion is relative to the cohesion coefficient γ_A, which is zero without surface tension.
  if (p.adhesion > 0.0 && p.surface_tension == 0.0)
    fail(deck.origin("bulk.adhesion") + ": bulk.adhesion > 0 needs bulk.surface_tension > 0 (the adhesion is β γ_A, and γ_A ∝ γ)");
  validate_bulk_params(p);
  return p;
}

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) fail("bulk parameters: " + what);
}

}  // namespace

void validate_bulk_params(const BulkParams& p) {
  require(std::isfinite(p.density) && p.density > 0, "bulk.density must be > 0 (kg/m³)");
  require(std::isfinite(p.sound_speed) && p.sound_speed > 0, "bulk.sound_speed must be > 0 (m/s)");
  require(std::isfinite(p.tait_exponent) && p.tait_exponent >= 1, "bulk.tait_exponent must be >= 1");
  require(std::isfinite(p.tensile_pressure_limit) && p.tensile_pressure_limit >= 0 && p.tensile_pressure_limit <= 1,
          "bulk.tensile_pressure_limit must be in [0, 1] (a fraction of ρ0c²)");
  require(std::isfinite(p.viscosity) && p.viscosity >= 0, "bulk.viscosity must be >= 0 (Pa·s)");
  require(std::isfinite(p.surface_tension) && p.surface_tension >= 0, "bulk.surface_tension must be >= 0 (N/m)");
  require(std::isfinite(p.surface_tension_calibration) && p.surface_tension_calibration > 0,
          "bulk.surface_tension_calibration must be > 0");
  require(std::isfinite(p.curvature_weight) && p.curvature_weight >= 0, "bulk.curvature_weight must be >= 0");
  require(std::isfinite(p.adhesion) && p.adhesion >= 0, "bulk.adhesion must be >= 0");
  require(p.adhesion == 0.0 || p.surface_tension > 0.0, "bulk.adhesion > 0 needs bulk.surface_tension > 0 (β is relative to γ_A)");
  require(std::isfinite(p.kernel_radius) && p.kernel_radius >= 1.5 && p.kernel_radius <= 6,
          "bulk.kernel_radius must be in [1.5, 6] (spacings)");
  require(std::isfinite(p.gravity[0]) && std::isfinite(p.gravity[1]) && std::isfinite(p.gravity[2]),
          "bulk.gravity must be finite");
  require(std::isfinite(p.cfl) && p.cfl > 0 && p.cfl <= 1, "run.cfl must be in (0, 1]");
  require(std::isfinite(p.max_speed) && p.max_speed > 0, "run.max_speed must be > 0 (m/s)");
}

}  // namespace tfsph
