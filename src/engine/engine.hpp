#pragma once
// The parallel engine: both species on one RCB decomposition, each with its own ghost layer
// (width = support radius + skin), Verlet neighbour lists rebuilt when some particle has moved
// more than half the skin, ghost freshness tracking per field, and exact global reductions.
#include <mpi.h>

#include <array>
#include <memory>
#include <optional>

#include "engine/step_context.hpp"
#include "parallel/decomposition.hpp"
#include "parallel/halo.hpp"

namespace tfsph {

struct EngineSettings {
  double skin_fraction = 0.1;          // Verlet skin as a fraction of the support radius (parallel.skin's default)
  double rebalance_threshold = 1.2;    // rebalance when max rank cost / mean rank cost exceeds it
  std::uint64_t rebalance_check_interval = 50;  // steps between imbalance checks
};

struct EngineStatistics {
  std::uint64_t neighbor_builds = 0, migrations = 0, particles_migrated = 0, rebalances = 0;
  double imbalance = 1.0;  // of the last check
};

class Engine final : public StepContext {
 public:
  Engine(MPI_Comm comm, EngineSettings settings);

  // Add a species with its field registry (which must declare a 3-component "position" with
  // kMigrated|kGhosted) and its support radius. Particles are then added with particles(s).
  void add_species(Species s, FieldRegistry registry, double support_radius);
  bool has_species(Species s) const { return static_cast<bool>(species_[index(s)]); }
  void set_support_radius(Species s, double support_radius);
  double support_radius(Species s) const { return state(s).support; }
  double list_radius(Species s) const { return state(s).support * (1 + settings_.skin_fraction); }

  // Collective: decompose space by the particles' current positions (on whatever ranks they
  // are), move every particle to its owner, build ghosts and neighbour lists.
  void distribute();
  // Collective: particles were added or removed on some ranks; rebuild at the next
  // positions_moved() (or now, with rebuild_now = true).
  void particles_changed(Species s, bool rebuild_now);
  void particles_changed(Species s) override { particles_changed(s, true); }
  // Tell the engine the current step, for the periodic imbalance check.
  void set_step(std::uint64_t step) { step_ = step; }

  // StepContext
  ParticleSet& particles(Species s) override { return state(s).particles; }
  const ParticleSet& particles(Species s) const { return state(s).particles; }
  const NeighborList& neighbors(Species s) override { return state(s).neighbors; }
  void update_ghosts(Species s, std::span<const FieldId> fields) override;
  void mark_written(Species s, std::span<const FieldId> fields) override;
  void positions_moved(Species s) override;
  void sum(std::span<ExactAccumulator> accumulators) override;
  double max(double local) override;
  double min(double local) override;
  MPI_Comm comm() const override { return comm_; }
  std::uint64_t state_version(Species s) const override { return state(s).version; }

  const Decomposition& decomposition() const { return decomposition_; }
  const EngineStatistics& statistics() const { return statistics_; }
  const HaloPlan& halo(Species s) const { return state(s).halo; }
  FieldId position_field(Species s) const { return state(s).position; }

 private:
  struct SpeciesState {
    explicit SpeciesState(Species s, FieldRegistry r) : particles(s, std::move(r)) {}
    ParticleSet particles;
    FieldId position = -1;
    double support = 0;
    HaloPlan halo;
    NeighborList neighbors;
    std::vector<char> ghost_fresh;          // per field
    std::vector<double> reference_position;  // owned positions at the last rebuild
    bool needs_rebuild = true;
    std::uint64_t version = 0;  // state_version
  };
  static size_t index(Species s) { return static_cast<size_t>(s); }
  SpeciesState& state(Species s);
  const SpeciesState& state(Species s) const;
  void rebuild(SpeciesState& st);
  // Reorder the film lists' candidates inside the support first (neighbors/active_prefix.hpp)
  // after the positions moved, owned and ghosts.
  void partition_lists(SpeciesState& st);
  void maybe_rebalance();
  void rebalance();

  MPI_Comm comm_;
  EngineSettings settings_;
  Decomposition decomposition_;
  std::array<std::unique_ptr<SpeciesState>, 2> species_;
  std::uint64_t step_ = 0, last_rebalance_check_ = 0;
  EngineStatistics statistics_;
};

}  // namespace tfsph
