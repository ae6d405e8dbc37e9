#include "neighbors/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "core/error.hpp"

namespace tfsph {

namespace {

// 21 bits per axis, offset so negative cells pack too: +-10^6 cells per axis.
constexpr std::int64_t kCellOffset = 1 << 20;

std::uint64_t pack_cell(std::int64_t cx, std::int64_t cy, std::int64_t cz) {
  return (static_cast<std::uint64_t>(cx + kCellOffset) << 42) | (static_cast<std::uint64_t>(cy + kCellOffset) << 21) |
         static_cast<std::uint64_t>(cz + kCellOffset);
}

std::int64_t cell_coordinate(double x, double inverse_size) {
  double c = std::floor(x * inverse_size);
  if (!(std::fabs(c) < static_cast<double>(kCellOffset - 2)))
    fail("neighbour search: a particle at coordinate " + std::to_string(x) +
         " is outside the cell grid (NaN position or too far from the origin for this support radius)");
  return static_cast<std::int64_t>(c);
}

}  // namespace

NeighborList build_neighbor_list(std::span<const double> positions, size_t n_owned,
                                 std::span<const std::uint64_t> ids, double radius) {
  const size_t n_total = ids.size();
  if (positions.size() < 3 * n_total) throw std::logic_error("build_neighbor_list: positions too short");
  if (!(radius > 0)) throw std::logic_error("build_neighbor_list: radius must be positive");
  const double inverse_size = 1.0 / radius;

  // Sort particles by cell key; a hash map finds each cell's range.
  std::vector<std::uint64_t> key(n_total);
  std::vector<std::uint32_t> order(n_total);
  for (size_t p = 0; p < n_total; ++p) {
    key[p] = pack_cell(cell_coordinate(positions[3 * p], inverse_size), cell_coordinate(positions[3 * p + 1], inverse_size),
                       cell_coordinate(positions[3 * p + 2], inverse_size));
    order[p] = static_cast<std::uint32_t>(p);
  }
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : ids[a] < ids[b];
  });
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells;
  cells.reserve(n_total / 4 + 1);
  for (size_t k = 0; k < n_total;) {
    size_t end = k + 1;
    while (end < n_total && key[order[end]] == key[order[k]]) ++end;
    cells.emplace(key[order[k]], std::make_pair(static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(end)));
    k = end;
  }

  NeighborList list;
  list.offset.assign(n_owned + 1, 0);
  const double r2 = radius * radius;
  std::vector<std::uint32_t> found;
  // Collect the neighbours of owned particle i into `found`, ascending global id.
  auto gather = [&](size_t i) {
    found.clear();
    const double xi = positions[3 * i], yi = positions[3 * i + 1], zi = positions[3 * i + 2];
    const std::int64_t cx = cell_coordinate(xi, inverse_size), cy = cell_coordinate(yi, inverse_size),
                       cz = cell_coordinate(zi, inverse_size);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          auto it = cells.find(pack_cell(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (std::uint32_t k = it->second.first; k < it->second.second; ++k) {
            const std::uint32_t j = order[k];
            if (j == i) continue;
            const double ex = positions[3 * j] - xi, ey = positions[3 * j + 1] - yi, ez = positions[3 * j + 2] - zi;
            if (ex * ex + ey * ey + ez * ez < r2) found.push_back(j);
          }
        }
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
