#pragma once
// What a physics step sees of the engine: particles, neighbour lists, ghost freshness and
// global reductions. A step is a list of passes; each pass names the fields it reads from
// neighbours and the fields it writes, and run_pass() brings exactly the read fields of the
// ghosts up to date first, so no pass reads a stale ghost.
#include <mpi.h>

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/exact_sum.hpp"
#include "core/log.hpp"
#include "neighbors/neighbor_list.hpp"
#include "particles/particle_set.hpp"

namespace tfsph {

class StepContext {
 public:
  virtual ~StepContext() = default;
  virtual ParticleSet& particles(Species s) = 0;
  // Candidates within support radius + skin (3D distance), ascending global id, self excluded.
  // Film lists carry an active prefix (NeighborList::within): the candidates inside the support
  // first, then the others, each run in ascending global id.
  virtual const NeighborList& neighbors(Species s) = 0;
  // Bring the ghost copies of these fields up to date (a no-op for fields already fresh).
  virtual void update_ghosts(Species s, std::span<const FieldId> fields) = 0;
  // The owned values of these fields changed: their ghosts are stale until updated, and the
  // species' state_version changes. Every write of owned state must be announced here (or by
  // positions_moved / particles_changed), and identically on every rank: results computed from
  // the state are reused while the version stands (FilmSolver::begin_step), and a rank that
  // reused while another recomputed would part ways at the next collective.
  virtual void mark_written(Species s, std::span<const FieldId> fields) = 0;
  // Owned positions changed: the engine migrates particles and rebuilds neighbour lists when
  // the skin is used up, else refreshes ghost positions. Particle indices may change.
  virtual void positions_moved(Species s) = 0;
  // Collective: owned particles of this species were added or removed on some ranks (reseeding,
  // transitions). Migrates, rebuilds ghosts and neighbour lists now; every ghost field is stale
  // afterwards, and particle indices may change.
  virtual void particles_changed(Species s) = 0;
  // Global reductions (collective). Sums are exact, hence independent of the rank count.
  virtual void sum(std::span<ExactAccumulator> accumulators) = 0;
  virtual double max(double local) = 0;
  virtual double min(double local) = 0;
  virtual MPI_Comm comm() const = 0;
  // Changes whenever this species' state may have changed: owned values written (mark_written),
  // positions moved, particles added, removed or migrated. An unchanged version means the same
  // state, so what was computed from it still holds (FilmSolver::begin_step; cf. PETSc's object
  // state counters).
  virtual std::uint64_t state_version(Species s) const = 0;
};

struct Pass {
  std::string name;            // also the PETSc log event name
  Species species = Species::kFilm;
  std::vector<FieldId> reads;  // fields read from neighbours (ghosts brought up to date first)
  std::vector<FieldId> writes; // fields written on owned particles (ghosts marked stale after)
  std::function<void(StepContext&)> run;
};

inline void run_pass(StepContext& context, const Pass& pass) {
  context.update_ghosts(pass.species, pass.reads);
  {
    ScopedEvent event(pass.name.c_str());
    pass.run(context);
  }
  context.mark_written(pass.species, pass.writes);
}

}  // namespace tfsph
