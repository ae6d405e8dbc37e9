#include "neighbors/cell_list.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/cpu_features.hpp"
#include "neighbors/cell_grid.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define TFSPH_CELL_LIST_AVX2 1
#else
#define TFSPH_CELL_LIST_AVX2 0
#endif

namespace tfsph {

namespace {

#if TFSPH_CELL_LIST_AVX2
// For the AVX2 filter: the lanes of 4 candidates whose bit is set in a 4-bit mask, packed to the
// front (the rest 0), for vpermilps; and how many there are.
struct CompressTable {
  std::int32_t lanes[16][4];
  int count[16];
};
constexpr CompressTable make_compress_table() {
  CompressTable t{};
  for (int mask = 0; mask < 16; ++mask) {
    int n = 0;
    for (int lane = 0; lane < 4; ++lane)
      if (mask >> lane & 1) t.lanes[mask][n++] = lane;
    t.count[mask] = n;
  }
  return t;
}
constexpr CompressTable kCompress = make_compress_table();
#endif

// The candidates of every particle of one cell: the particles of the 27 cells around it, in
// ascending global id, as plain arrays the distance loops stream through. Gathered once per
// cell, so the cell lookups and the id ordering are shared by all the particles of the cell.
class Neighbourhood {
 public:
  void gather(const CellGrid& grid, const CellGrid::Cell& cell, std::span<const double> positions,
              std::span<const std::uint64_t> ids) {
    // Each cell's particles are already in ascending id (CellGrid): collect them as sorted
    // runs, then merge the runs pairwise.
    const std::span<const std::uint32_t> order = grid.order();
    merged_.clear();
    bounds_.assign(1, 0);
    grid.for_each_cell_near(cell, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end; ++k) merged_.push_back({ids[order[k]], order[k]});
      bounds_.push_back(static_cast<std::uint32_t>(merged_.size()));
    });
    merge_runs();
    // Padded to whole groups of 4 for the AVX2 loops: NaN positions fail every distance test.
    size_ = merged_.size();
    const size_t padded = (size_ + 3) / 4 * 4;
    x_.resize(padded), y_.resize(padded), z_.resize(padded), index_.resize(padded);
    for (size_t m = 0; m < size_; ++m) {
      const std::uint32_t j = merged_[m].index;
      x_[m] = positions[3 * j], y_[m] = positions[3 * j + 1], z_[m] = positions[3 * j + 2];
      index_[m] = j;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (size_t m = size_; m < padded; ++m) x_[m] = y_[m] = z_[m] = nan, index_[m] = 0;
  }

  // Room collect() needs in its output (the candidates, padded).
  size_t capacity() const { return index_.size(); }

  // How many candidates j != i lie closer than sqrt(r2) to x (particle i's position).
  size_t count(std::uint32_t i, const double* x, double r2) const {
#if TFSPH_CELL_LIST_AVX2
    if (vector_) return count_avx2(i, x, r2);
#endif
    size_t found = 0;
    for (size_t m = 0; m < size_; ++m) found += accepts(m, i, x, r2);
    return found;
  }

  // Writes those candidates to out (room for capacity() entries), in ascending id; returns how
  // many.
  size_t collect(std::uint32_t i, const double* x, double r2, std::uint32_t* out) const {
#if TFSPH_CELL_LIST_AVX2
    if (vector_) return collect_avx2(i, x, r2, out);
#endif
    size_t found = 0;
    for (size_t m = 0; m < size_; ++m) {
      out[found] = index_[m];  // kept only if accepted: no branch in the loop
      found += accepts(m, i, x, r2);
    }
    return found;
  }

 private:
  struct Candidate {
    std::uint64_t id;
    std::uint32_t index;
  };

  // The distance test of every neighbour search in tfsph, operation for operation: e = x_j − x_i,
  // then (ex ex + ey ey) + ez ez < r2 (no FMA contraction: -ffp-contract=off), so the lists do
  // not depend on how the candidates are visited.
  bool accepts(size_t m, std::uint32_t i, const double* x, double r2) const {
    const double ex = x_[m] - x[0], ey = y_[m] - x[1], ez = z_[m] - x[2];
    return (ex * ex + ey * ey + ez * ez < r2) & (index_[m] != i);
  }

#if TFSPH_CELL_LIST_AVX2
  // accepts() for candidates m .. m + 3 as bits 0..3: the same IEEE operations in the same order
  // (intrinsics never fuse into FMA).
  __attribute__((target("avx2"))) int accepts4(size_t m, __m256i self, const __m256d x[3], __m256d r2) const {
    const __m256d ex = _mm256_sub_pd(_mm256_loadu_pd(&x_[m]), x[0]);
    const __m256d ey = _mm256_sub_pd(_mm256_loadu_pd(&y_[m]), x[1]);
    const __m256d ez = _mm256_sub_pd(_mm256_loadu_pd(&z_[m]), x[2]);
    const __m256d d2 =
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ex, ex), _mm256_mul_pd(ey, ey)), _mm256_mul_pd(ez, ez));
    const __m256i j = _mm256_cvtepu32_epi64(_mm_loadu_si128(reinterpret_cast<const __m128i*>(&index_[m])));
    const __m256d is_self = _mm256_castsi256_pd(_mm256_cmpeq_epi64(j, self));
    return _mm256_movemask_pd(_mm256_andnot_pd(is_self, _mm256_cmp_pd(d2, r2, _CMP_LT_OQ)));
  }

  __attribute__((target("avx2"))) size_t count_avx2(std::uint32_t i, const double* x, double r2) const {
    const __m256d xi[3] = {_mm256_set1_pd(x[0]), _mm256_set1_pd(x[1]), _mm256_set1_pd(x[2])};
    const __m256i self = _mm256_set1_epi64x(i);
    const __m256d r2v = _mm256_set1_pd(r2);
    size_t found = 0;
    for (size_t m = 0; m < index_.size(); m += 4) found += kCompress.count[accepts4(m, self, xi, r2v)];
    return found;
  }

  // Each group of 4 stores all 4 indices, the accepted ones packed to the front (so out needs
  // capacity() entries), then advances by the accepted count.
  __attribute__((target("avx2"))) size_t collect_avx2(std::uint32_t i, const double* x, double r2,
                                                      std::uint32_t* out) const {
    const __m256d xi[3] = {_mm256_set1_pd(x[0]), _mm256_set1_pd(x[1]), _mm256_set1_pd(x[2])};
    const __m256i self = _mm256_set1_epi64x(i);
    const __m256d r2v = _mm256_set1_pd(r2);
    size_t found = 0;
    for (size_t m = 0; m < index_.size(); m += 4) {
      const int mask = accepts4(m, self, xi, r2v);
      const __m128 j = _mm_castsi128_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(&index_[m])));
      const __m128i lanes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(kCompress.lanes[mask]));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + found), _mm_castps_si128(_mm_permutevar_ps(j, lanes)));
      found += kCompress.count[mask];
    }
    return found;
  }
#endif

  // Merges the sorted runs merged_[bounds_[r], bounds_[r + 1]) into one, in ascending id.
  // Pairwise, so each pass halves the number of runs (5 passes for 27 cells).
  void merge_runs() {
    const auto by_id = [](const Candidate& a, const Candidate& b) { return a.id < b.id; };
    spare_.resize(merged_.size());
    while (bounds_.size() > 2) {
      const size_t n_bounds = bounds_.size(), end = bounds_.back();
      size_t kept = 0;  // bounds_ is rewritten in place: entry kept <= r is never read again
      size_t r = 0;
      for (; r + 2 < n_bounds; r += 2) {
        std::merge(merged_.begin() + bounds_[r], merged_.begin() + bounds_[r + 1], merged_.begin() + bounds_[r + 1],
                   merged_.begin() + bounds_[r + 2], spare_.begin() + bounds_[r], by_id);
        bounds_[kept++] = bounds_[r];
      }
      if (r + 1 < n_bounds) {  // an odd run out: carried over as it is
        std::copy(merged_.begin() + bounds_[r], merged_.begin() + end, spare_.begin() + bounds_[r]);
        bounds_[kept++] = bounds_[r];
      }
      bounds_[kept++] = static_cast<std::uint32_t>(end);
      bounds_.resize(kept);
      merged_.swap(spare_);
    }
  }

  std::vector<Candidate> merged_, spare_;
  std::vector<std::uint32_t> bounds_;
  size_t size_ = 0;                // candidates; the arrays below are padded to a multiple of 4
  std::vector<double> x_, y_, z_;  // their positions, ascending id
  std::vector<std::uint32_t> index_;
#if TFSPH_CELL_LIST_AVX2
  bool vector_ = avx2_loops_allowed();  // TFSPH_FILM_SIMD=0 forces the scalar loops
#endif
};

bool holds_owned(const CellGrid& grid, const CellGrid::Cell& cell, size_t n_owned) {
  const std::span<const std::uint32_t> order = grid.order();
  for (std::uint32_t k = cell.begin; k < cell.end; ++k)
    if (order[k] < n_owned) return true;
  return false;
}

// set_row appends a wide row's entries to `wide` in call order, here cell by cell; put them in
// row order, as a row-by-row build leaves them, so the list is the same bit for bit.
void put_wide_rows_in_row_order(NeighborList& list) {
  if (list.wide.empty()) return;
  std::vector<std::uint32_t> wide;
  wide.reserve(list.wide.size());
  for (size_t i = 0; i < list.n_particles(); ++i) {
    if (!list.is_wide(i)) continue;
    const std::uint32_t* w = list.wide.data() + (list.base[i] & ~NeighborList::kWideFlag);
    list.base[i] = NeighborList::kWideFlag | static_cast<std::uint32_t>(wide.size());
    wide.insert(wide.end(), w, w + list.count(i));
  }
  list.wide = std::move(wide);
}

}  // namespace

NeighborList build_neighbor_list(std::span<const double> positions, size_t n_owned,
                                 std::span<const std::uint64_t> ids, double radius) {
  const size_t n_total = ids.size();
  if (positions.size() < 3 * n_total) throw std::logic_error("build_neighbor_list: positions too short");
  if (!(radius > 0)) throw std::logic_error("build_neighbor_list: radius must be positive");
  const CellGrid grid(positions, ids, radius, "neighbour search");
  const std::span<const std::uint32_t> order = grid.order();
  const double r2 = radius * radius;

  // Cell by cell: gather the neighbourhood of a cell holding owned particles once, then test
  // each of its owned particles against it. Two passes, count then fill: the delta array is
  // allocated once at its exact size (the lists are most of a particle's memory), and each row
  // comes out in ascending global id (the order every gather loop sums in) with no sort.
  NeighborList list;
  list.offset.assign(n_owned + 1, 0);
  Neighbourhood near;
  auto for_each_owned_in_cell = [&](auto&& visit) {
    for (const CellGrid::Cell& cell : grid.cells()) {
      if (!holds_owned(grid, cell, n_owned)) continue;
      near.gather(grid, cell, positions, ids);
      for (std::uint32_t k = cell.begin; k < cell.end; ++k)
        if (order[k] < n_owned) visit(order[k]);
    }
  };

  for_each_owned_in_cell(
      [&](std::uint32_t i) { list.offset[i + 1] = static_cast<std::uint32_t>(near.count(i, &positions[3 * i], r2)); });
  std::uint64_t total = 0;
  for (size_t i = 0; i < n_owned; ++i) {
    total += list.offset[i + 1];
    check_neighbor_total(total, n_owned, "neighbour search");
    list.offset[i + 1] = static_cast<std::uint32_t>(total);
  }

  list.base.assign(n_owned, 0);
  list.delta.resize(static_cast<size_t>(list.offset[n_owned]) + NeighborList::kDeltaPad);
  std::vector<std::uint32_t> row;
  for_each_owned_in_cell([&](std::uint32_t i) {
    if (row.size() < near.capacity()) row.resize(near.capacity());
    const size_t n = near.collect(i, &positions[3 * i], r2, row.data());
    list.set_row(i, row.data(), n);
  });
  put_wide_rows_in_row_order(list);
  return list;
}

}  // namespace tfsph
