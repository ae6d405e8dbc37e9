#pragma once
// Active prefixes of neighbour lists (NeighborList::within): once the positions have moved (owned
// and ghosts), reorder each particle's candidates so those closer than `radius` come first. Both
// runs stay in ascending global id (a merge of the previous prefix and suffix, O(candidates)), so
// a loop over the prefix that tests the distance against `radius` accepts exactly the candidates,
// in exactly the order, that the same loop over the whole list accepted before.
#include <cstdint>
#include <span>

#include "neighbors/neighbor_list.hpp"

namespace tfsph {

// x: 3 positions per local particle (owned and ghosts); ids: their global ids.
void partition_active(NeighborList& list, const double* x, std::span<const std::uint64_t> ids, double radius);

}  // namespace tfsph
