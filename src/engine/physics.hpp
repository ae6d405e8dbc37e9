#pragma once
// A physics style: what a scene type plugs into the run loop. The loop owns time, frames,
// output and checkpoints; a style owns its fields, its initial particles and its step.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/step_context.hpp"

namespace tfsph {

// State a style keeps outside the particle fields (bubble gas constants, id counters ...),
// saved into checkpoints under these names.
struct PhysicsState {
  std::map<std::string, double> scalars;
  std::map<std::string, std::vector<double>> arrays;
};

class Physics {
 public:
  virtual ~Physics() = default;
  virtual bool uses_species(Species s) const = 0;
  // Called once, before any particle exists.
  virtual void declare_fields(Species s, FieldRegistry& registry) = 0;
  virtual double support_radius(Species s) const = 0;
  // Fresh start: append this rank's share of the initial particles (any split will do, the
  // engine distributes them), with global ids that do not depend on the rank count.
  virtual void create_particles(StepContext& context, int rank, int size) = 0;
  // After the particles are distributed (fresh start) or restored (restart = true).
  virtual void initialize(StepContext& context, bool restart) = 0;
  // Start of the step from `time` (collective): the run loop calls it before stable_dt and
  // advance, on the state the step starts from, i.e. after whatever changed it (a restart, the
  // last step's transitions, reseeding, rebalancing). A style computes here, once, what both
  // stable_dt and advance read of that state (the film: Algorithm 1's fields, the gas, the
  // time-step stiffness). Both must still work without it (tests call them alone), so it saves
  // work but changes no result.
  virtual void begin_step(StepContext& /*context*/, double /*time*/, std::uint64_t /*step*/) {}
  // Largest stable step for the current state (collective).
  virtual double stable_dt(StepContext& context) = 0;
  // Advance from `time` by `dt`; `step` is the index of this step (collective).
  virtual void advance(StepContext& context, double time, double dt, std::uint64_t step) = 0;
  // A row of the diagnostics CSV (collective; names with units, e.g. "kinetic_energy_J").
  virtual std::vector<std::string> diagnostic_columns() const { return {}; }
  virtual std::vector<double> diagnostics(StepContext& /*context*/) { return {}; }
  virtual PhysicsState save_state() const { return {}; }
  virtual void load_state(const PhysicsState& /*state*/) {}
};

}  // namespace tfsph
