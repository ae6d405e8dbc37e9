#pragma once
// Neighbour lists in compressed-row form. For owned particle i, neighbors(i) are local indices
// (owned or ghost) of every particle within the list radius (support radius + skin), excluding
// i itself, in ascending global id. That canonical order makes every gather loop sum in the same
// order for any rank count. Physics passes still test the actual distance: between rebuilds the
// list is a superset of the particles inside the support.
#include <cstdint>
#include <span>
#include <vector>

namespace tfsph {

struct NeighborList {
  std::vector<std::uint64_t> offset;  // size n_owned + 1
  std::vector<std::uint32_t> index;   // local particle indices

  size_t n_particles() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::span<const std::uint32_t> of(size_t i) const {
    return {index.data() + offset[i], static_cast<size_t>(offset[i + 1] - offset[i])};
  }
  size_t total() const { return index.size(); }
  size_t bytes() const { return offset.capacity() * sizeof(std::uint64_t) + index.capacity() * sizeof(std::uint32_t); }
};

}  // namespace tfsph
