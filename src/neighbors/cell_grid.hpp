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
  // One occupied cell: its integer coordinates and its particles, order()[begin, end), in
  // ascending global id.
  struct Cell {
    std::int64_t cx, cy, cz;
    std::uint32_t begin, end;
  };

  // Bin the particles (3 positions each) into cells of `cell_size`; `what` names the search in
  // the error for a particle outside the grid (NaN, or too far from the origin).
  CellGrid(std::span<const double> positions, std::span<const std::uint64_t> ids, double cell_size, std::string what);

  // Call visit(j) for every binned particle j in the 27 cells around x.
  template <class Visit>
  void for_each_near(const double* x, Visit&& visit) const {
    visit_27_cells(coordinate(x[0]), coordinate(x[1]), coordinate(x[2]),
                   [&](std::uint32_t begin, std::uint32_t end) {
                     for (std::uint32_t k = begin; k < end; ++k) visit(order_[k]);
                   });
  }

  // Call visit(begin, end) for each occupied cell of the 27 around `cell` (itself included), in
  // a fixed order; [begin, end) is that cell's range of order().
  template <class Visit>
  void for_each_cell_near(const Cell& cell, Visit&& visit) const {
    visit_27_cells(cell.cx, cell.cy, cell.cz, visit);
  }

  // The occupied cells, in ascending packed key (the order of order()).
  const std::vector<Cell>& cells() const { return occupied_; }
  // The binned particles sorted by (cell, global id).
  std::span<const std::uint32_t> order() const { return order_; }

 private:
  template <class Visit>
  void visit_27_cells(std::int64_t cx, std::int64_t cy, std::int64_t cz, Visit&& visit) const {
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(pack(cx + dx, cy + dy, cz + dz));
          if (it != cells_.end()) visit(it->second.first, it->second.second);
        }
  }

  static std::uint64_t pack(std::int64_t cx, std::int64_t cy, std::int64_t cz);
  std::int64_t coordinate(double x) const;

  double inverse_size_;
  std::string what_;
  std::vector<std::uint32_t> order_;  // particles sorted by (cell, id)
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells_;  // cell -> range of order_
  std::vector<Cell> occupied_;                                                       // the same cells, listed
};

}  // namespace tfsph
