#pragma once
// The ghost layer of one species as a plan object: send lists are built once per neighbour
// rebuild, then forward() copies the owners' values of any set of fields into the ghosts as
// often as the physics needs (one message per neighbouring rank per call).
#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

#include "parallel/decomposition.hpp"
#include "particles/particle_set.hpp"

namespace tfsph {

class HaloPlan {
 public:
  // Collective. Every owned particle within `width` of another rank's region (box test, so a
  // superset of the sphere) is sent to that rank, however far away the rank is. Replaces the
  // ghosts of `particles` by the new ones and sets their ids and positions.
  void build(const Decomposition& decomposition, ParticleSet& particles, FieldId position, double width);

  // Collective. Copy the owned values of `fields` into the ghost copies on other ranks.
  void forward(ParticleSet& particles, std::span<const FieldId> fields);

  size_t ghosts_received() const { return recv_total_; }
  size_t copies_sent() const;
  std::uint64_t bytes_forwarded() const { return bytes_forwarded_; }

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  std::vector<int> send_ranks_, recv_ranks_;
  std::vector<std::vector<std::uint32_t>> send_index_;  // per entry of send_ranks_
  std::vector<size_t> recv_offset_, recv_count_;        // per entry of recv_ranks_, into ghosts
  size_t recv_total_ = 0;
  std::vector<double> send_buffer_, recv_buffer_;
  std::uint64_t bytes_forwarded_ = 0;
};

}  // namespace tfsph
