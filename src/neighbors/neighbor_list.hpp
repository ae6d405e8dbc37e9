#pragma once
// Neighbour lists in compressed-row form. For owned particle i, neighbors(i) are local indices
// (owned or ghost) of every particle within the list radius (support radius + skin), excluding
// i itself, in ascending global id. That canonical order makes every gather loop sum in the same
// order for any rank count. Physics passes still test the actual distance: between rebuilds the
// list is a superset of the particles inside the support.
//
// Active prefix (optional, partition_active in neighbors/active_prefix.hpp): the candidates of i
// closer than the active radius at the last partition come first, then the others, each run in
// ascending global id. A loop that accepts only candidates closer than the active radius (or a
// smaller one) therefore sees the accepted ones in ascending id, as before; within() gives such a
// loop just the prefix, so it skips the candidates outside the support.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace tfsph {

// Offsets are 32-bit (4 bytes per particle less): a rank's lists may hold at most
// kMaxNeighborEntries candidates in all; the builders refuse more (check_neighbor_total).
inline constexpr std::uint64_t kMaxNeighborEntries = 0xffffffffULL;

// Throws std::length_error naming `what` when `total` candidates do not fit 32-bit offsets.
inline void check_neighbor_total(std::uint64_t total, size_t n_owned, const char* what) {
  if (total > kMaxNeighborEntries)
    throw std::length_error(std::string(what) + ": the lists of this rank's " + std::to_string(n_owned) +
                            " particles hold more than 2^32 - 1 candidates; run on more ranks");
}

struct NeighborList {
  std::vector<std::uint32_t> offset;  // size n_owned + 1
  std::vector<std::uint32_t> index;   // local particle indices
  std::vector<std::uint32_t> active;  // empty, or per owned particle the length of its active prefix
  double active_radius2 = 0.0;        // square of the active radius (when `active` is filled)
  // 1 + the largest index in `index` when partition_active last ran (0: not known), so passes
  // sizing per-particle tables need not scan every list (film_operators.hpp neighbor_extent).
  // Code that changes `index` afterwards resets it to 0 or partitions again.
  std::uint32_t index_extent = 0;

  size_t n_particles() const { return offset.empty() ? 0 : offset.size() - 1; }
  // All candidates of i: one ascending-id run, or for a partitioned list (active filled) the
  // prefix inside the partition radius and the rest, each ascending.
  std::span<const std::uint32_t> of(size_t i) const {
    return {index.data() + offset[i], static_cast<size_t>(offset[i + 1] - offset[i])};
  }
  // The candidates of i a loop needs that accepts only j with |x_j − x_i|² < support² (computed
  // as (dx dx + dy dy) + dz dz with d = x_j − x_i): the active prefix of a partitioned list, or
  // the whole list of an unpartitioned one; either way the accepted candidates come in ascending
  // id. A partitioned list is two ascending runs (prefix, rest), so a support beyond the
  // partition radius would sum out of id order: refused.
  std::span<const std::uint32_t> within(size_t i, double support) const {
    if (active.empty()) return of(i);
    if (!(support * support <= active_radius2))
      throw std::logic_error("NeighborList::within: support beyond the radius the list is partitioned at");
    return {index.data() + offset[i], active[i]};
  }
  size_t total() const { return index.size(); }
  size_t bytes() const {
    return offset.capacity() * sizeof(std::uint32_t) + index.capacity() * sizeof(std::uint32_t) +
           active.capacity() * sizeof(std::uint32_t);
  }
};

// The largest entry of neighbors.index (0 for none); eight at a time in AVX2 where allowed (a
// scalar scan of every candidate cost ~440 instructions per particle with SSE2 alone).
std::uint32_t largest_neighbor_index(const NeighborList& neighbors);

}  // namespace tfsph
