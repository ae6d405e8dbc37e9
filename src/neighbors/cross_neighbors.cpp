#include "neighbors/cross_neighbors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"

namespace tfsph {

namespace {

constexpr std::int64_t kCellOffset = 1 << 20;

std::uint64_t pack_cell(std::int64_t cx, std::int64_t cy, std::int64_t cz) {
  return (static_cast<std::uint64_t>(cx + kCellOffset) << 42) | (static_cast<std::uint64_t>(cy + kCellOffset) << 21) |
         static_cast<std::uint64_t>(cz + kCellOffset);
}

std::int64_t cell_coordinate(double x, double inverse_size) {
  const double c = std::floor(x * inverse_size);
  if (!(std::fabs(c) < static_cast<double>(kCellOffset - 2)))
    fail("cross-species neighbour search: a particle at coordinate " + std::to_string(x) +
         " is outside the cell grid (NaN position or too far from the origin for this radius)");
  return static_cast<std::int64_t>(c);
}

}  // namespace

NeighborList build_cross_neighbor_list(std::span<const double> positions_a, size_t n_owned_a,
                                       std::span<const double> positions_b, std::span<const std::uint64_t> ids_b,
                                       double radius) {
  const size_t n_b = ids_b.size();
  if (positions_a.size() < 3 * n_owned_a || positions_b.size() < 3 * n_b)
    throw std::logic_error("build_cross_neighbor_list: positions too short");
  if (!(radius > 0)) throw std::logic_error("build_cross_neighbor_list: radius must be positive");
  const double inverse_size = 1.0 / radius;

  // B particles bucketed by cell of size `radius`, each bucket in ascending id.
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  cells.reserve(n_b / 4 + 1);
  for (size_t p = 0; p < n_b; ++p)
    cells[pack_cell(cell_coordinate(positions_b[3 * p], inverse_size), cell_coordinate(positions_b[3 * p + 1], inverse_size),
                    cell_coordinate(positions_b[3 * p + 2], inverse_size))]
        .push_back(static_cast<std::uint32_t>(p));

  NeighborList list;
  list.offset.assign(n_owned_a + 1, 0);
  const double r2 = radius * radius;
  std::vector<std::uint32_t> found;
  for (size_t i = 0; i < n_owned_a; ++i) {
    found.clear();
    const double xi = positions_a[3 * i], yi = positions_a[3 * i + 1], zi = positions_a[3 * i + 2];
    const std::int64_t cx = cell_coordinate(xi, inverse_size), cy = cell_coordinate(yi, inverse_size),
                       cz = cell_coordinate(zi, inverse_size);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          auto it = cells.find(pack_cell(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (std::uint32_t j : it->second) {
            const double ex = positions_b[3 * j] - xi, ey = positions_b[3 * j + 1] - yi, ez = positions_b[3 * j + 2] - zi;
            if (ex * ex + ey * ey + ez * ez < r2) found.push_back(j);
          }
        }
    std::sort(found.begin(), found.end(), [&](std::uint32_t a, std::uint32_t b) { return ids_b[a] < ids_b[b]; });
    list.index.insert(list.index.end(), found.begin(), found.end());
    list.offset[i + 1] = list.index.size();
  }
  return list;
}

}  // namespace tfsph
