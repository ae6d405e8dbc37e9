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
  list.offset.assign(n_owned + 1, 0);
  const double r2 = radius * radius;
  std::vector<std::uint32_t> found;
  // Collect the neighbours of owned particle i into `found`, ascending global id.
  auto gather = [&](size_t i) {
    found.clear();
    const double xi = positions[3 * i], yi = positions[3 * i + 1], zi = positions[3 * i + 2];
    grid.for_each_near(&positions[3 * i], [&](std::uint32_t j) {
      if (j == i) return;
      const double ex = positions[3 * j] - xi, ey = positions[3 * j + 1] - yi, ez = positions[3 * j + 2] - zi;
      if (ex * ex + ey * ey + ez * ez < r2) found.push_back(j);
    });
    std::sort(found.begin(), found.end(), [&](std::uint32_t a, std::uint32_t b) { return ids[a] < ids[b]; });
  };
  // Reserve from a 1-in-64 sample (plus 10%) so the index array does not double as it grows:
  // the lists are most of a particle's memory.
  size_t sampled = 0, sample_count = 0;
  for (size_t i = 0; i < n_owned; i += 64, ++sample_count) {
    gather(i);
    sampled += found.size();
  }
  if (sample_count > 0) list.index.reserve(static_cast<size_t>(1.1 * static_cast<double>(sampled) / static_cast<double>(sample_count) * static_cast<double>(n_owned)) + 64);
  for (size_t i = 0; i < n_owned; ++i) {
    gather(i);
    list.index.insert(list.index.end(), found.begin(), found.end());
    list.offset[i + 1] = list.index.size();
  }
  return list;
}

}  // namespace tfsph
