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
  // Count, then fill: the index array is allocated once at its exact size (the lists are most
  // of a particle's memory, so no growth by doubling and no per-particle temporaries).
  list.offset.assign(n_owned + 1, 0);
  std::uint64_t total = 0;
  for (size_t i = 0; i < n_owned; ++i) {
    grid.for_each_near(&positions[3 * i], [&](std::uint32_t j) { total += inside(i, j); });
    check_neighbor_total(total, n_owned, "neighbour search");
    list.offset[i + 1] = static_cast<std::uint32_t>(total);
  }
  list.index.resize(list.offset[n_owned]);
  for (size_t i = 0; i < n_owned; ++i) {
    std::uint32_t* out = list.index.data() + list.offset[i];
    std::uint32_t* const begin = out;
    grid.for_each_near(&positions[3 * i], [&](std::uint32_t j) {
      if (inside(i, j)) *out++ = j;
    });
    // Ascending global id (the canonical order every gather loop sums in).
    std::sort(begin, out, [&](std::uint32_t a, std::uint32_t b) { return ids[a] < ids[b]; });
  }
  return list;
}

}  // namespace tfsph
