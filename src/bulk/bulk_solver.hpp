#pragma once
// The bulk (volumetric, codimension-0) solver of §7.1: weakly compressible SPH with the state
// equation (18) or Tait, Morris viscosity and Akinci et al. 2013 surface tension (cohesion +
// curvature), as a visible list of passes (engine/step_context.hpp). Same life cycle as FilmSolver:
//   BulkSolver solver(deck);                 // or BulkSolver(BulkParams)
//   solver.declare_fields(registry);         // before the bulk ParticleSet is made
//   ... the scene fills position, velocity, (mass), (surfactant, thickness_nm) ...
//   solver.setup(context, options);          // fresh start: masses, density, normals
//   or solver.load_state(context, saved);    // restart: particles come from the checkpoint
//   loop: dt = min(solver.stable_dt(context), frame remainder); solver.advance(context, dt, t, step);
//
// One step (ρ, p, n are those of the current positions, from the end of the last step or setup):
//   BulkForces     reads x u m ρ p n   writes a      (pressure, viscosity, cohesion, curvature, g,
//                                                    adhesion to the solids: bulk_adhesion.hpp)
//   BulkIntegrate  (local, speed check) writes u, x  (symplectic Euler; solid boundaries hook)
//   BulkDensity    reads x m           writes ρ, p   (summation, eq. 18 / Tait)
//   BulkNormals    reads x m ρ         writes n      (Akinci colour-field normal)
#include <cstdint>
#include <string>
#include <vector>

#include "boundary/implicit_solid.hpp"
#include "bulk/bulk_adhesion.hpp"
#include "bulk/bulk_fields.hpp"
#include "bulk/bulk_params.hpp"
#include "bulk/bulk_time_step.hpp"
#include "engine/physics.hpp"
#include "engine/step_context.hpp"

namespace tfsph {

class Deck;

// Bulk particle ids start at 2^62, so they never meet film ids (0..N−1, and reseeded film ids with
// bit 63 set); a scene numbers its bulk particles kFirstBulkId + k (docs/architecture.md).
inline constexpr std::uint64_t kFirstBulkId = std::uint64_t{1} << 62;

struct BulkSetupOptions {
  double spacing = 0.0;  // initial particle spacing Δx [m]; H = kernel_radius × Δx
};

// Whole-bulk diagnostics, exact global reductions (the same on any rank count).
struct BulkDiagnostics {
  double particles = 0.0;
  double mass = 0.0;                      // Σ m [kg]
  double volume = 0.0;                    // Σ m/ρ0 [m³], the rest volume
  double kinetic_energy = 0.0;            // ½ Σ m |u|² [J]
  double momentum[3] = {0.0, 0.0, 0.0};   // Σ m u [kg·m/s]
  double centre[3] = {0.0, 0.0, 0.0};     // centre of mass [m]
  double gyration_radius = 0.0;           // √(Σ m |x − c|² / Σ m) [m]
  double sph_volume = 0.0;                // Σ m/ρ [m³], the current volume
  double core_pressure = 0.0;             // mean p of the particles within R/2 of the centre [Pa]
  double core_total_pressure = 0.0;       // mean p + p^coh (cohesion virial) there: the mechanical pressure [Pa]
  double laplace_pressure = 0.0;          // 2γ/R, R = (3 Σ m/ρ / 4π)^(1/3) [Pa]
  double min_density = 0.0, max_density = 0.0;  // [kg/m³]
  double max_speed = 0.0;                 // [m/s]
};

class BulkSolver {
 public:
  explicit BulkSolver(const BulkParams& params);
  explicit BulkSolver(const Deck& deck);

  const BulkParams& params() const { return params_; }
  const BulkFields& declare_fields(FieldRegistry& registry);
  const BulkFields& fields() const { return fields_; }

  // Fresh start (collective). Validates the particles (finite positions), sets m = ρ0/S where the
  // scene left m = 0 (S = Σ W over the cubic lattice of spacing Δx, so a lattice is at rest
  // density), then computes ρ, p and n.
  void setup(StepContext& context, const BulkSetupOptions& options);
  // Restart instead of setup (collective): recompute ρ, p, n from the checkpointed state.
  void restore(StepContext& context, double spacing);
  // Checkpoint scalars: "bulk.spacing".
  void save_state(PhysicsState& state) const;
  void load_state(StepContext& context, const PhysicsState& state);

  // Solid boundaries (§7.4) the integrate step corrects velocities against (from the deck's
  // `boundaries` when made from a deck).
  // Bulk particles within H of a solid are also pulled to it by Akinci's adhesion when
  // bulk.adhesion β > 0 (bulk_adhesion.hpp).
  void set_solids(std::vector<ImplicitSolid> solids) {
    solids_ = std::move(solids);
    adhesion_tables_.clear();
  }

  std::vector<std::string> diagnostic_columns() const;
  std::vector<double> diagnostic_row(const BulkDiagnostics& d) const;

  std::vector<Pass> step_passes(double dt, double time, std::uint64_t step);
  void advance(StepContext& context, double dt, double time, std::uint64_t step);

  // Collective.
  double stable_dt(StepContext& context) { return time_step_limits(context).dt(); }
  BulkTimeStepLimits time_step_limits(StepContext& context);
  BulkDiagnostics diagnostics(StepContext& context);

  double spacing() const { return spacing_; }
  double support_radius() const { return params_.kernel_radius * spacing_; }
  // γ_A of Akinci's model for this spacing (bulk_params.hpp).
  double gamma_akinci() const;
  // The rest mass ρ0/S of a lattice particle at this spacing.
  double lattice_mass() const;

 private:
  void run_density(StepContext& context);
  void run_normals(StepContext& context);
  void run_forces(StepContext& context, double time);
  void run_integrate(StepContext& context, double dt, double time);

  BulkParams params_;
  BulkFields fields_;
  bool fields_declared_ = false;
  double spacing_ = 0.0;
  std::vector<ImplicitSolid> solids_;
  std::vector<SolidAdhesionTable> adhesion_tables_;  // built at the first step that needs them
};

}  // namespace tfsph
