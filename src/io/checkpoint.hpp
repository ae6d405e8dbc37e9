#pragma once
// Checkpoints: one HDF5 file per checkpoint, written collectively by all ranks and readable on
// any number of ranks (decisions.md 13).
//
// File layout (format "tfsph-checkpoint", version 1):
//   /<species>/<field>   float64 (N, components), every kCheckpointed field of the registry
//   /<species>/id        uint64 (N,), rows in the order the writing ranks held them
//     each dataset has an attribute `checksum` (see checkpoint_checksum); each species group
//     has attributes `count` and `next_free_id`
//   / attributes         format, format_version, step, time, dt, next_frame, rng_seed,
//                        physics_hash, code_version, writer_ranks
//   /meta/deck           the resolved deck (YAML text)
//   /meta/bubble_gas_constants   float64 (B,), may be empty
//   /meta/extra_scalars  group whose attributes are the extra scalars
//   /meta/extra_arrays   group of float64 (n,) datasets, the extra arrays
#include <mpi.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "particles/particle_set.hpp"

namespace tfsph {

inline constexpr const char* kCheckpointFormat = "tfsph-checkpoint";
inline constexpr int kCheckpointFormatVersion = 1;

// Everything a restart needs besides the particle fields.
struct CheckpointMeta {
  std::uint64_t step = 0;
  double time = 0.0;  // s
  double dt = 0.0;    // s, the step size the next step would have used
  std::int64_t next_frame = 0;
  std::map<Species, std::uint64_t> next_free_id;  // id counter per species; one entry per species written
  std::uint64_t rng_seed = 0;
  std::vector<double> bubble_gas_constants;  // p_b V_b per bubble [Pa m^3]
  std::string deck_yaml;                     // resolved deck
  std::string physics_hash;
  // Later physics adds state here without a format change. Names: non-empty, no '/'.
  std::map<std::string, double> extra_scalars;
  std::map<std::string, std::vector<double>> extra_arrays;
};

struct CheckpointData {
  CheckpointMeta meta;
  std::string path;
  std::string code_version;  // TFSPH_GIT_VERSION of the writer
  int writer_ranks = 0;
  int format_version = 0;
  std::map<Species, std::uint64_t> global_count;  // particles per species in the file
};

// "checkpoint_<step, 9 digits>.h5"
std::string checkpoint_file_name(std::uint64_t step);

// Collective. Writes directory/checkpoint_<step>.h5.tmp, fsyncs it, renames it to .h5, points
// directory/latest at it (atomic replace), then deletes all but the newest `keep` (>= 1)
// checkpoints with step <= meta.step and any stale .tmp files left by an interrupted write.
// Checkpoints with a larger step (an abandoned run after a restart from an older one) are left.
// The directory is created if needed. Rank 0's `meta` is the one stored. Only owned
// particles are written. Throws tfsph::Error on every rank on failure (no partial .h5 appears).
void write_checkpoint(MPI_Comm comm, const std::string& directory, const std::vector<const ParticleSet*>& species,
                      const CheckpointMeta& meta, int keep);

// "latest" → directory/<name stored in directory/latest>; anything else is a path used as is.
// Reads a small file; call it on every rank (Error if the pointer is missing or empty).
std::string resolve_checkpoint_path(const std::string& arg, const std::string& directory);

// Collective, on any number of ranks. Every rank gets an even contiguous slab of each species'
// rows (rank r of P: rows [r*N/P, (r+1)*N/P) up to rounding), with all kCheckpointed fields and
// ids filled, other fields zero, no ghosts. `species` must be exactly the species in the file,
// with the same checkpointed fields (name and components). Every dataset's checksum is
// verified. Failures throw the same tfsph::Error on every rank.
CheckpointData read_checkpoint(MPI_Comm comm, const std::string& path, const std::vector<ParticleSet*>& species);

// The integrity checksum stored with each dataset: the sum mod 2^64 over particles and
// components of a 64-bit mix of (id, component, the value's bits); for `id` the sum of a mix of
// the id. A sum is independent of row order and of the rank count.
std::uint64_t checkpoint_checksum(const std::uint64_t* ids, const double* values, std::size_t count, int components);
std::uint64_t checkpoint_id_checksum(const std::uint64_t* ids, std::size_t count);

}  // namespace tfsph
