#pragma once
// The hashed cell grid both neighbour searches use: cubic cells of one size aligned to the
// global origin (so the cells are the same on every rank), only occupied cells stored, the
// particles of a cell kept in ascending global id.
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tfsph {

class CellGrid {
 public:
  // Bin the particles (3 positions each) into cells of `cell_size`; `what` names the search in
  // the error for a particle outside the grid (NaN, or too far from the origin).
  CellGrid(std::span<const double> positions, std::span<const std::uint64_t> ids, double cell_size, std::string what);

  // Call visit(j) for every binned particle j in the 27 cells around x.
  template <class Visit>
  void for_each_near(const double* x, Visit&& visit) const {
    const std::int64_t cx = coordinate(x[0]), cy = coordinate(x[1]), cz = coordinate(x[2]);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(pack(cx + dx, cy + dy, cz + dz));
          if (it == cells_.end()) continue;
          for (std::uint32_t k = it->second.first; k < it->second.second; ++k) visit(order_[k]);
        }
  }

 private:
  static std::uint64_t pack(std::int64_t cx, std::int64_t cy, std::int64_t cz);
  std::int64_t coordinate(double x) const;

  double inverse_size_;
  std::string what_;
  std::vector<std::uint32_t> order_;  // particles sorted by (cell, id)
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells_;  // cell -> range of order_
};

}  // namespace tfsph
