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
//
// Storage (the lists are most of a particle's memory): per particle a 32-bit base, its smallest
// candidate index, and one 16-bit delta (index − base) per candidate, in list order. A particle
// whose candidates span more than 65,535 indices (e.g. owned and ghost neighbours far apart in
// the local numbering) keeps its candidates as 32-bit entries in `wide` instead (its base holds
// kWideFlag | position in `wide`; its delta slots are unused).
//
// SPAN VALIDITY: of(i) and within(i, …) decode into a scratch buffer of the list (wide particles
// return their entries directly), so the span they return stays valid only until the next of()
// or within() call on the SAME list object (another particle's call overwrites it; a call for the
// same particle writes the same values). A loop that needs two particles' lists at once copies
// one (decode(i, out)). Not thread-safe on one list object (no threads in tfsph).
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

namespace detail {
// out[k] = base + delta[k] for k < n; in AVX2 where allowed (chosen at the first call), then
// reading up to delta[n + 31] and writing up to out[n + 31] (NeighborList pads both).
extern void (*decode_neighbor_deltas)(std::uint32_t base, const std::uint16_t* delta, size_t n, std::uint32_t* out);
}  // namespace detail

struct NeighborList {
  static constexpr std::uint32_t kWideFlag = 0x80000000u;  // in base: entries in `wide`
  static constexpr std::uint32_t kMaxDelta = 0xffffu;
  // Spare entries at the end of `delta` and of the scratch beyond the longest row: the decoder
  // reads and writes whole groups of 32.
  static constexpr size_t kDeltaPad = 32;

  std::vector<std::uint32_t> offset;  // size n_owned + 1, into `delta`
  std::vector<std::uint32_t> base;    // per owned particle: smallest candidate, or kWideFlag | start in `wide`
  std::vector<std::uint16_t> delta;   // candidate − base, per particle in list order; + kDeltaPad spare
  std::vector<std::uint32_t> wide;    // the candidates of the particles whose span exceeds kMaxDelta
  std::vector<std::uint32_t> active;  // empty, or per owned particle the length of its active prefix
  double active_radius2 = 0.0;        // square of the active radius (when `active` is filled)
  // 1 + the largest candidate index (0: none, or not known), set by the builders and from_csr
  // and kept by partition_active (it reorders only), so passes sizing per-particle tables need
  // not scan every list (film_operators.hpp neighbor_extent).
  std::uint32_t index_extent = 0;

  // A list from plain compressed rows: offsets (n + 1, offsets[0] = 0) into indices; each row
  // kept in its order. For tests and the builders' own use.
  static NeighborList from_csr(std::span<const std::uint32_t> offsets, std::span<const std::uint32_t> indices);
  // Plain compressed rows of this list (offsets, indices), every row in its current order.
  void to_csr(std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& indices) const;

  size_t n_particles() const { return offset.empty() ? 0 : offset.size() - 1; }
  size_t count(size_t i) const { return static_cast<size_t>(offset[i + 1] - offset[i]); }
  bool is_wide(size_t i) const { return (base[i] & kWideFlag) != 0; }

  // All candidates of i: one ascending-id run, or for a partitioned list (active filled) the
  // prefix inside the partition radius and the rest, each ascending. Valid until the next
  // of()/within() on this list (see SPAN VALIDITY above).
  std::span<const std::uint32_t> of(size_t i) const { return first(i, count(i)); }
  // The candidates of i a loop needs that accepts only j with |x_j − x_i|² < support² (computed
  // as (dx dx + dy dy) + dz dz with d = x_j − x_i): the active prefix of a partitioned list, or
  // the whole list of an unpartitioned one; either way the accepted candidates come in ascending
  // id. A partitioned list is two ascending runs (prefix, rest), so a support beyond the
  // partition radius would sum out of id order: refused. Valid until the next of()/within().
  std::span<const std::uint32_t> within(size_t i, double support) const {
    if (active.empty()) return of(i);
    if (!(support * support <= active_radius2))
      throw std::logic_error("NeighborList::within: support beyond the radius the list is partitioned at");
    return first(i, active[i]);
  }
  // Copies all candidates of i (as of(i)) into out, which it resizes; no scratch involved.
  void decode(size_t i, std::vector<std::uint32_t>& out) const;

  size_t total() const { return offset.empty() ? 0 : offset.back(); }
  size_t bytes() const {
    return offset.capacity() * sizeof(std::uint32_t) + base.capacity() * sizeof(std::uint32_t) +
           delta.capacity() * sizeof(std::uint16_t) + wide.capacity() * sizeof(std::uint32_t) +
           active.capacity() * sizeof(std::uint32_t) + scratch_.capacity() * sizeof(std::uint32_t);
  }

  // Builders. set_row: particle `row`'s n candidates c (in list order) when offset (complete),
  // base and delta were sized beforehand (offset[row + 1] − offset[row] == n). append_row: the
  // next particle's, appending to offset (which starts as {0}), base and delta. Both keep
  // index_extent and the scratch size up to date; a candidate index must be < 2^31.
  void set_row(size_t row, const std::uint32_t* c, size_t n);
  void append_row(const std::uint32_t* c, size_t n);
  // Rewrites particle i's candidates with the same set in another order (c: count(i) entries,
  // may point into this list's scratch). Used by partition_active.
  void reorder_row(size_t i, const std::uint32_t* c);

 private:
  std::span<const std::uint32_t> first(size_t i, size_t n) const {
    const std::uint32_t b = base[i];
    if (b & kWideFlag) return {wide.data() + (b & ~kWideFlag), n};
    detail::decode_neighbor_deltas(b, delta.data() + offset[i], n, scratch_.data());
    return {scratch_.data(), n};
  }
  mutable std::vector<std::uint32_t> scratch_;  // the longest row + kDeltaPad (of() and within() decode here)
};

// The largest candidate index (0 for none).
std::uint32_t largest_neighbor_index(const NeighborList& neighbors);

}  // namespace tfsph
