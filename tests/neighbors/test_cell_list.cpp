// build_neighbor_list (cell by cell, neighbourhoods gathered once per cell in ascending id)
// against the row-by-row builder it replaced, kept here as the reference: the lists must be
// the same bit for bit (offsets, bases, deltas, wide entries, and so every row in the same
// order), on uniform boxes, a thin spherical sheet, clusters, duplicate positions, particles on
// cell boundaries and rows wide enough for 32-bit storage, always with ghosts present.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "neighbors/cell_grid.hpp"
#include "neighbors/cell_list.hpp"

namespace tfsph {
namespace {

// The builder before the cell-by-cell version: per owned particle, the 27 cells around it,
// count then fill, each row sorted by global id.
NeighborList reference_build(std::span<const double> positions, size_t n_owned, std::span<const std::uint64_t> ids,
                             double radius) {
  const CellGrid grid(positions, ids, radius, "neighbour search");
  NeighborList list;
  const double r2 = radius * radius;
  auto inside = [&](size_t i, std::uint32_t j) {
    const double ex = positions[3 * j] - positions[3 * i], ey = positions[3 * j + 1] - positions[3 * i + 1],
                 ez = positions[3 * j + 2] - positions[3 * i + 2];
    return j != i && ex * ex + ey * ey + ez * ez < r2;
  };
  list.offset.assign(n_owned + 1, 0);
  std::uint64_t total = 0;
  for (size_t i = 0; i < n_owned; ++i) {
    grid.for_each_near(&positions[3 * i], [&](std::uint32_t j) { total += inside(i, j); });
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
    std::sort(row.begin(), row.end(), [&](std::uint32_t a, std::uint32_t b) { return ids[a] < ids[b]; });
    list.set_row(i, row.data(), row.size());
  }
  return list;
}

struct Cloud {
  std::vector<double> x;
  std::vector<std::uint64_t> ids;
  size_t n_owned = 0;
};

// Unique ids, shuffled so ghosts and owned particles interleave in id order.
void shuffled_ids(Cloud& c, std::mt19937_64& rng) {
  c.ids.resize(c.x.size() / 3);
  std::iota(c.ids.begin(), c.ids.end(), std::uint64_t{1} << 40);
  std::shuffle(c.ids.begin(), c.ids.end(), rng);
}

Cloud uniform_box(size_t n, size_t n_owned, double side, std::mt19937_64& rng) {
  Cloud c;
  std::uniform_real_distribution<double> u(-0.5 * side, 0.5 * side);
  c.x.resize(3 * n);
  for (double& v : c.x) v = u(rng);
  c.n_owned = n_owned;
  shuffled_ids(c, rng);
  return c;
}

// A film: points on a sphere of radius 1, a shell 1% thick.
Cloud sphere_shell(size_t n, size_t n_owned, std::mt19937_64& rng) {
  Cloud c;
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> thickness(0.995, 1.005);
  c.x.resize(3 * n);
  for (size_t p = 0; p < n; ++p) {
    double v[3] = {g(rng), g(rng), g(rng)};
    const double s = thickness(rng) / std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int k = 0; k < 3; ++k) c.x[3 * p + k] = s * v[k];
  }
  c.n_owned = n_owned;
  shuffled_ids(c, rng);
  return c;
}

// Dense Gaussian blobs in a sparse background.
Cloud clusters(size_t n, size_t n_owned, std::mt19937_64& rng) {
  Cloud c;
  std::uniform_real_distribution<double> u(-1.0, 1.0), pick(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 0.03);
  const double centre[4][3] = {{0.2, 0.1, -0.3}, {-0.5, 0.4, 0.2}, {0.6, -0.6, 0.5}, {0.0, 0.0, 0.0}};
  c.x.resize(3 * n);
  for (size_t p = 0; p < n; ++p) {
    const bool background = pick(rng) < 0.2;
    const double* m = centre[p % 4];
    for (int k = 0; k < 3; ++k) c.x[3 * p + k] = background ? u(rng) : m[k] + g(rng);
  }
  c.n_owned = n_owned;
  shuffled_ids(c, rng);
  return c;
}

// Copies the positions of random particles onto others (owned onto owned, owned onto ghosts and
// the reverse): coincident particles are neighbours of each other, never of themselves.
void duplicate_positions(Cloud& c, size_t copies, std::mt19937_64& rng) {
  std::uniform_int_distribution<size_t> any(0, c.ids.size() - 1);
  for (size_t k = 0; k < copies; ++k) {
    const size_t from = any(rng), to = any(rng);
    for (int d = 0; d < 3; ++d) c.x[3 * to + d] = c.x[3 * from + d];
  }
}

// A lattice at half the radius: every other plane lies exactly on a cell boundary (cells are
// one radius wide from the origin), and lattice neighbours two steps apart are exactly one
// radius away (outside: the test is strict).
Cloud lattice_on_cell_boundaries(double radius, std::mt19937_64& rng) {
  Cloud c;
  for (int a = -4; a <= 4; ++a)
    for (int b = -4; b <= 4; ++b)
      for (int d = -4; d <= 4; ++d)
        for (int q : {a, b, d}) c.x.push_back(0.5 * radius * q);
  c.n_owned = c.x.size() / 3 / 2;
  shuffled_ids(c, rng);
  return c;
}

void expect_identical(const NeighborList& got, const NeighborList& want, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(got.offset, want.offset);
  ASSERT_EQ(got.base, want.base);
  ASSERT_EQ(got.delta, want.delta);
  ASSERT_EQ(got.wide, want.wide);
  ASSERT_EQ(got.index_extent, want.index_extent);
  std::vector<std::uint32_t> go, gi, wo, wi;
  got.to_csr(go, gi);
  want.to_csr(wo, wi);
  ASSERT_EQ(go, wo);
  ASSERT_EQ(gi.size(), wi.size());
  for (size_t k = 0; k < gi.size(); ++k) ASSERT_EQ(gi[k], wi[k]) << "entry " << k;
}

void check(const Cloud& c, double radius, const char* what) {
  const NeighborList got = build_neighbor_list(c.x, c.n_owned, c.ids, radius);
  const NeighborList want = reference_build(c.x, c.n_owned, c.ids, radius);
  ASSERT_GT(want.total(), 0u) << what << ": a case with no neighbours tests nothing";
  expect_identical(got, want, what);
  // Rows in ascending global id.
  for (size_t i = 0; i < got.n_particles(); ++i) {
    const auto row = got.of(i);
    for (size_t k = 1; k < row.size(); ++k) ASSERT_LT(c.ids[row[k - 1]], c.ids[row[k]]) << what << " row " << i;
  }
}

// The radius giving about `neighbours` neighbours at `n_per_volume` points per unit volume.
double radius_for(double neighbours, double n_per_volume) {
  return std::cbrt(3 * neighbours / (4 * M_PI * n_per_volume));
}

TEST(CellList, UniformBoxesMatchTheRowByRowBuilder) {
  std::mt19937_64 rng(11);
  for (size_t n : {50, 2000, 6000}) {
    const Cloud c = uniform_box(n, 2 * n / 3, 2.0, rng);
    for (double neighbours : {5.0, 50.0, 150.0}) check(c, radius_for(neighbours, static_cast<double>(n) / 8), "box");
  }
}

// A rank's real layout: owned particles in its region (x < 0), ghosts in a halo beside it
// (0 <= x < radius), so whole cells hold only ghosts and are never gathered for themselves.
TEST(CellList, OwnedRegionWithAGhostHaloMatchesTheRowByRowBuilder) {
  std::mt19937_64 rng(17);
  const double radius = 0.12;
  std::uniform_real_distribution<double> owned_x(-1.0, 0.0), halo_x(0.0, radius), across(-0.5, 0.5);
  Cloud c;
  const size_t n_owned = 4000, n_ghosts = 600;
  for (size_t p = 0; p < n_owned + n_ghosts; ++p) {
    c.x.push_back(p < n_owned ? owned_x(rng) : halo_x(rng));
    c.x.push_back(across(rng));
    c.x.push_back(across(rng));
  }
  c.n_owned = n_owned;
  shuffled_ids(c, rng);
  check(c, radius, "owned region and ghost halo");
}

TEST(CellList, ThinSphericalSheetMatchesTheRowByRowBuilder) {
  std::mt19937_64 rng(12);
  const size_t n = 8000;
  const Cloud c = sphere_shell(n, 5000, rng);
  const double spacing = std::sqrt(4 * M_PI / static_cast<double>(n));
  for (double r : {2.0, 4.5, 6.0}) check(c, r * spacing, "sphere shell");
}

TEST(CellList, ClustersAndDuplicatePositionsMatchTheRowByRowBuilder) {
  std::mt19937_64 rng(13);
  Cloud c = clusters(5000, 3000, rng);
  check(c, 0.02, "clusters");
  check(c, 0.1, "clusters, large radius");
  duplicate_positions(c, 500, rng);
  check(c, 0.02, "clusters with duplicates");
  Cloud box = uniform_box(3000, 1000, 1.0, rng);
  duplicate_positions(box, 1000, rng);
  check(box, radius_for(30, 3000), "box with duplicates");
}

TEST(CellList, ParticlesOnCellBoundariesMatchTheRowByRowBuilder) {
  std::mt19937_64 rng(14);
  for (double radius : {0.5, 0.25, 1.0 / 3.0}) check(lattice_on_cell_boundaries(radius, rng), radius, "lattice");
  // The same lattice seen with a slightly larger radius: the exact-distance pairs come in.
  Cloud c = lattice_on_cell_boundaries(0.5, rng);
  check(c, std::nextafter(0.5, 1.0), "lattice, radius just above the spacing");
}

// Owned particles 0..n/2 and ghosts n/2..n spatially mixed in a box of 80,000: rows span more
// than 65,535 indices, so many are stored wide; `wide` must come out in row order too.
TEST(CellList, WideRowsMatchTheRowByRowBuilder) {
  std::mt19937_64 rng(15);
  const size_t n = 80000;
  const Cloud c = uniform_box(n, n / 2, 1.0, rng);
  const double radius = radius_for(20, static_cast<double>(n));
  const NeighborList want = reference_build(c.x, c.n_owned, c.ids, radius);
  size_t wide_rows = 0;
  for (size_t i = 0; i < want.n_particles(); ++i) wide_rows += want.is_wide(i);
  ASSERT_GT(wide_rows, 100u);
  ASSERT_LT(wide_rows, want.n_particles());
  expect_identical(build_neighbor_list(c.x, c.n_owned, c.ids, radius), want, "wide rows");
}

TEST(CellList, NoOwnedParticlesAndLoneParticles) {
  std::mt19937_64 rng(16);
  const Cloud c = uniform_box(100, 0, 1.0, rng);
  expect_identical(build_neighbor_list(c.x, 0, c.ids, 0.3), reference_build(c.x, 0, c.ids, 0.3), "no owned");
  const std::vector<double> one = {0.1, 0.2, 0.3};
  const std::vector<std::uint64_t> id = {7};
  const NeighborList lone = build_neighbor_list(one, 1, id, 1.0);
  expect_identical(lone, reference_build(one, 1, id, 1.0), "one particle");
  EXPECT_EQ(lone.count(0), 0u);
  const NeighborList empty = build_neighbor_list({}, 0, {}, 1.0);
  EXPECT_EQ(empty.n_particles(), 0u);
}

}  // namespace
}  // namespace tfsph
