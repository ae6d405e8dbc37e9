#pragma once
// Moving particles to the rank that owns their position. Conserving: the global particle count
// is compared before and after, and a mismatch stops the run.
#include "parallel/decomposition.hpp"
#include "particles/particle_set.hpp"

namespace tfsph {

// Collective. Sends every owned particle whose position another rank owns to that rank, with
// all fields flagged kMigrated and its id; ghosts are dropped. Any distance is handled, since
// the owner is looked up in the global cut tree. Returns the number of particles this rank sent.
size_t migrate(const Decomposition& decomposition, ParticleSet& particles, FieldId position);

// Collective: global number of owned particles (exact, 64-bit).
std::uint64_t global_count(MPI_Comm comm, const ParticleSet& particles);

}  // namespace tfsph
