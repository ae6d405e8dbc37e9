#include "neighbors/cell_grid.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace tfsph {

namespace {
// 21 bits per axis, offset so negative cells pack too: +-10^6 cells per axis.
constexpr std::int64_t kCellOffset = 1 << 20;
}  // namespace

std::uint64_t CellGrid::pack(std::int64_t cx, std::int64_t cy, std::int64_t cz) {
  return (static_cast<std::uint64_t>(cx + kCellOffset) << 42) | (static_cast<std::uint64_t>(cy + kCellOffset) << 21) |
         static_cast<std::uint64_t>(cz + kCellOffset);
}

std::int64_t CellGrid::coordinate(double x) const {
  const double c = std::floor(x * inverse_size_);
  if (!(std::fabs(c) < static_cast<double>(kCellOffset - 2)))
    fail(what_ + ": a particle at coordinate " + std::to_string(x) +
         " is outside the cell grid (NaN position or too far from the origin for this radius)");
  return static_cast<std::int64_t>(c);
}

CellGrid::CellGrid(std::span<const double> positions, std::span<const std::uint64_t> ids, double cell_size,
                   std::string what)
    : inverse_size_(1.0 / cell_size), what_(std::move(what)) {
  const size_t n = ids.size();
  std::vector<std::uint64_t> key(n);
  order_.resize(n);
  for (size_t p = 0; p < n; ++p) {
    key[p] = pack(coordinate(positions[3 * p]), coordinate(positions[3 * p + 1]), coordinate(positions[3 * p + 2]));
    order_[p] = static_cast<std::uint32_t>(p);
  }
  std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : ids[a] < ids[b];
  });
  cells_.reserve(n / 4 + 1);
  for (size_t k = 0; k < n;) {
    size_t end = k + 1;
    while (end < n && key[order_[end]] == key[order_[k]]) ++end;
    const auto begin32 = static_cast<std::uint32_t>(k), end32 = static_cast<std::uint32_t>(end);
    cells_.emplace(key[order_[k]], std::make_pair(begin32, end32));
    const double* x = &positions[3 * order_[k]];
    occupied_.push_back({coordinate(x[0]), coordinate(x[1]), coordinate(x[2]), begin32, end32});
    k = end;
  }
}

}  // namespace tfsph
