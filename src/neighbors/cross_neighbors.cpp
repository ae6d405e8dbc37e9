#include "neighbors/cross_neighbors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "neighbors/cell_grid.hpp"

namespace tfsph {

NeighborList build_cross_neighbor_list(std::span<const double> positions_a, size_t n_owned_a,
                                       std::span<const double> positions_b, std::span<const std::uint64_t> ids_b,
                                       double radius) {
  const size_t n_b = ids_b.size();
  if (positions_a.size() < 3 * n_owned_a || positions_b.size() < 3 * n_b)
    throw std::logic_error("build_cross_neighbor_list: positions too short");
  if (!(radius > 0)) throw std::logic_error("build_cross_neighbor_list: radius must be positive");
  const CellGrid grid(positions_b, ids_b, radius, "cross-species neighbour search");

  NeighborList list;
  list.offset.assign(1, 0);
  const double r2 = radius * radius;
  std::vector<std::uint32_t> found;
  for (size_t i = 0; i < n_owned_a; ++i) {
    found.clear();
    const double xi = positions_a[3 * i], yi = positions_a[3 * i + 1], zi = positions_a[3 * i + 2];
    grid.for_each_near(&positions_a[3 * i], [&](std::uint32_t j) {
      const double ex = positions_b[3 * j] - xi, ey = positions_b[3 * j + 1] - yi, ez = positions_b[3 * j + 2] - zi;
      if (ex * ex + ey * ey + ez * ez < r2) found.push_back(j);
    });
    std::sort(found.begin(), found.end(), [&](std::uint32_t a, std::uint32_t b) { return ids_b[a] < ids_b[b]; });
    list.append_row(found.data(), found.size());  // checks the total
  }
  return list;
}

}  // namespace tfsph
