#include "neighbors/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "neighbors/cell_grid.hpp"

namespace tfsph {

NeighborList build_neighbor_list(std::span<const double> positions, size_t n_owned,
                                 std::span<const std::uint64_t> ids, double radius) {
  const size_t n_total = ids.size();
  if (positions.size() < 3 * n_total) throw std::logic_error("build_neighbor_list: positions too short");
  if (!(radius > 0)) throw std::logic_error("build_neighbor_list: radius must be positive");
  const CellGrid grid(positions, ids, radius, "neighbour search");

  NeighborList list;
  const double r2 = radius * radius;
  auto inside = [&](size_t i, std::uint32_t j) {
    const double ex = positions[3 * j] - positions[3 * i], ey = positions[3 * j + 1] - positions[3 * i + 1],
                 ez = positions[3 * j + 2] - positions[3 * i + 2];
    return j != i && ex * ex + ey * ey + ez * ez < r2;
  };
  // Count, then fill: the delta array is allocated once at its exact size (the lists are most
  // of a particle's memory, so no growth by doubling); each row is sorted in a small buffer and
  // encoded (NeighborList::set_row).
  list.offset.assign(n_owned + 1, 0);
  std::uint64_t total = 0;
  for (size_t i = 0; i < n_owned; ++i) {
    grid.for_each_near(&positions[3 * i], [&](std::uint32_t j) { total += inside(i, j); });
    check_neighbor_total(total, n_owned, "neighbour search");
    list.offset[i + 1] = static_cast<std::uint32_t>(total);
  }
  list.base.assign(n_owned, 0);
  list.delta.resize(static_cast<size_t>(list.offset[n_owned]) + NeighborList::kDeltaPad);
  std::vector<std::uint32_t> row;
  for (size_t i = 0; i < n_owned; ++i) {
    row.clear();
    grid.for_each_near(&positions[3 * i], [&](std::uint32_t j) {
      if (inside(i, j)) row.push_back(j);
    });
    // Ascending global id (the canonical order every gather loop sums in).
    std::sort(row.begin(), row.end(), [&](std::uint32_t a, std::uint32_t b) { return ids[a] < ids[b]; });
    list.set_row(i, row.data(), row.size());
  }
  return list;
}

}  // namespace tfsph
