#pragma once
// Neighbour search on a hashed cell grid aligned to the global origin: the cells are the same on
// every rank, and only occupied cells are stored, so a thin film in a large box costs little.
#include <cstdint>
#include <span>

#include "neighbors/neighbor_list.hpp"

namespace tfsph {

// For each owned particle i < n_owned, every particle j != i (owned or ghost) with
// |x_j - x_i| < radius, ordered by ascending global id. `positions` holds 3 values per particle.
NeighborList build_neighbor_list(std::span<const double> positions, size_t n_owned,
                                 std::span<const std::uint64_t> ids, double radius);

}  // namespace tfsph
