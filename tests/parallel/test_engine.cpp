// The parallel engine: decomposition, ghosts, neighbour lists, migration. Each rank generates
// the same global particle set (a pure function of the id), so every rank can check its own
// particles against a brute-force answer computed from the whole set.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <iterator>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <type_traits>

#include "core/random.hpp"
#include "engine/engine.hpp"
#include "neighbors/active_prefix.hpp"
#include "parallel/migration.hpp"

using namespace tfsph;

namespace {

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int world_size() {
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

FieldRegistry test_registry() {
  FieldRegistry r;
  r.declare({"position", 3, kStateField, "m", "position"});
  r.declare({"tag", 1, kStateField, "1", "a function of the id"});
  r.declare({"scratch", 2, kGhosted, "1", "ghosted, not migrated"});
  return r;
}

// Global particle set: film on a unit sphere, or bulk uniform in a box; position from the id.
std::array<double, 3> position_of(Species s, std::uint64_t id) {
  CounterRandom r(2024);
  double u = r.uniform(id, 0, RandomStream::kTest, 0), v = r.uniform(id, 0, RandomStream::kTest, 1),
         w = r.uniform(id, 0, RandomStream::kTest, 2);
  if (s == Species::kFilm) {
    double z = 2 * u - 1, phi = 2 * M_PI * v, rho = std::sqrt(1 - z * z);
    return {rho * std::cos(phi), rho * std::sin(phi), z};
  }
  return {2 * u - 1, 1.2 * v - 0.6, 0.8 * w - 0.4};
}

double tag_of(std::uint64_t id) { return std::sin(0.001 * static_cast<double>(id)) + 1e-3 * static_cast<double>(id); }

// Each rank starts with an arbitrary slab (round robin by id), unrelated to the decomposition.
void fill_slab(Engine& engine, Species s, std::uint64_t n) {
  ParticleSet& p = engine.particles(s);
  const FieldId x = p.fields().require("position"), tag = p.fields().require("tag");
  for (std::uint64_t id = static_cast<std::uint64_t>(world_rank()); id < n; id += static_cast<std::uint64_t>(world_size())) {
    size_t i = p.add_owned(id);
    auto pos = position_of(s, id);
    std::copy(pos.begin(), pos.end(), p.data(x) + 3 * i);
    p.data(tag)[i] = tag_of(id);
  }
}

std::vector<std::uint64_t> brute_force_neighbors(Species s, std::uint64_t id, std::uint64_t n, double radius) {
  auto xi = position_of(s, id);
  std::vector<std::uint64_t> out;
  for (std::uint64_t j = 0; j < n; ++j) {
    if (j == id) continue;
    auto xj = position_of(s, j);
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (xj[k] - xi[k]) * (xj[k] - xi[k]);
    if (d2 < radius * radius) out.push_back(j);
  }
  return out;
}

void check_species(Species s, std::uint64_t n, double support) {
  Engine engine(MPI_COMM_WORLD, EngineSettings{});
  engine.add_species(s, test_registry(), support);
  fill_slab(engine, s, n);
  engine.distribute();
  ParticleSet& p = engine.particles(s);
  EXPECT_EQ(global_count(MPI_COMM_WORLD, p), n);
  const FieldId x = p.fields().require("position"), tag = p.fields().require("tag"),
                scratch = p.fields().require("scratch");
  // Ownership follows the decomposition.
  for (size_t i = 0; i < p.n_owned(); ++i) {
    ASSERT_EQ(engine.decomposition().owner(p.data(x) + 3 * i), world_rank());
  }
  // Forward exchange: ghosts equal their owners.
  for (size_t i = 0; i < p.n_owned(); ++i) {
    p.data(scratch)[2 * i] = 3.0 * static_cast<double>(p.ids()[i]);
    p.data(scratch)[2 * i + 1] = -tag_of(p.ids()[i]);
  }
  const FieldId fields[] = {tag, scratch};
  engine.mark_written(s, fields);
  engine.update_ghosts(s, fields);
  if (world_size() > 1) {
    EXPECT_GT(p.n_ghost(), 0u);
  }
  for (size_t g = p.n_owned(); g < p.n_total(); ++g) {
    const std::uint64_t id = p.ids()[g];
    auto pos = position_of(s, id);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(p.data(x)[3 * g + k], pos[static_cast<size_t>(k)]);
    ASSERT_EQ(p.data(tag)[g], tag_of(id));
    ASSERT_EQ(p.data(scratch)[2 * g], 3.0 * static_cast<double>(id));
    ASSERT_EQ(p.data(scratch)[2 * g + 1], -tag_of(id));
  }
  // Neighbour lists: equal (as ordered id lists) to brute force over the whole set; hence the
  // same at every rank count.
  const NeighborList& list = engine.neighbors(s);
  const double radius = engine.list_radius(s);
  size_t checked = 0;
  for (size_t i = 0; i < p.n_owned(); i += 7) {  // every 7th particle keeps brute force cheap
    std::vector<std::uint64_t> got;
    for (std::uint32_t j : list.of(i)) got.push_back(p.ids()[j]);
    std::vector<std::uint64_t> expected = brute_force_neighbors(s, p.ids()[i], n, radius);
    if (s == Species::kFilm) {
      // The film lists hold the candidates inside the support first, then the others, each run
      // in ascending id (the active prefix, neighbors/active_prefix.hpp).
      const std::vector<std::uint64_t> inside = brute_force_neighbors(s, p.ids()[i], n, support);
      std::vector<std::uint64_t> outside;
      std::set_difference(expected.begin(), expected.end(), inside.begin(), inside.end(), std::back_inserter(outside));
      expected = inside;
      expected.insert(expected.end(), outside.begin(), outside.end());
      ASSERT_EQ(list.within(i, support).size(), inside.size()) << "particle id " << p.ids()[i];
    }
    ASSERT_EQ(got, expected) << "particle id " << p.ids()[i];
    ++checked;
  }
  std::uint64_t total_checked = checked, all = 0;
  MPI_Allreduce(&total_checked, &all, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_GE(all, n / 7);
}

}  // namespace

TEST(Engine, FilmNeighborsMatchBruteForce) { check_species(Species::kFilm, 20000, 0.05); }
TEST(Engine, BulkNeighborsMatchBruteForce) { check_species(Species::kBulk, 20000, 0.06); }

// RCB balances the particle count: every rank within 1% of the mean (the cut bisection
// resolves the weighted median to 2^-60 of the extent, so only ties can unbalance it).
TEST(Engine, DecompositionBalances) {
  Engine engine(MPI_COMM_WORLD, EngineSettings{});
  engine.add_species(Species::kFilm, test_registry(), 0.05);
  fill_slab(engine, Species::kFilm, 30000);
  engine.distribute();
  double n = static_cast<double>(engine.particles(Species::kFilm).n_owned());
  double largest = engine.max(n), smallest = engine.min(n), mean = 30000.0 / world_size();
  EXPECT_LE(largest, mean * 1.01 + 1);
  EXPECT_GE(smallest, mean * 0.99 - 1);
}

// Migration conserves particles and carries every migrated field, even for moves across the
// whole domain (many ghost widths); non-migrated scratch fields are not carried.
TEST(Engine, MigrationConservesAndHandlesLongMoves) {
  Engine engine(MPI_COMM_WORLD, EngineSettings{});
  engine.add_species(Species::kBulk, test_registry(), 0.05);
  const std::uint64_t n = 5000;
  fill_slab(engine, Species::kBulk, n);
  engine.distribute();
  ParticleSet& p = engine.particles(Species::kBulk);
  const FieldId x = p.fields().require("position"), tag = p.fields().require("tag");
  // Mirror every particle through the origin: most change owner, moving up to the box size.
  for (size_t i = 0; i < p.n_owned(); ++i)
    for (int k = 0; k < 3; ++k) p.data(x)[3 * i + k] = -p.data(x)[3 * i + k];
  engine.positions_moved(Species::kBulk);
  EXPECT_EQ(global_count(MPI_COMM_WORLD, p), n);
  std::vector<std::uint64_t> ids(p.ids().begin(), p.ids().begin() + static_cast<long>(p.n_owned()));
  for (size_t i = 0; i < p.n_owned(); ++i) {
    auto pos = position_of(Species::kBulk, p.ids()[i]);
    for (int k = 0; k < 3; ++k) ASSERT_EQ(p.data(x)[3 * i + k], -pos[static_cast<size_t>(k)]);
    ASSERT_EQ(p.data(tag)[i], tag_of(p.ids()[i]));
    ASSERT_EQ(engine.decomposition().owner(p.data(x) + 3 * i), world_rank());
  }
  // Id set complete: gather all ids.
  int count = static_cast<int>(ids.size());
  std::vector<int> counts(static_cast<size_t>(world_size())), displs(static_cast<size_t>(world_size()));
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::partial_sum(counts.begin(), counts.end() - 1, displs.begin() + 1);
  std::vector<std::uint64_t> all(n);
  MPI_Allgatherv(ids.data(), count, MPI_UINT64_T, all.data(), counts.data(), displs.data(), MPI_UINT64_T, MPI_COMM_WORLD);
  std::sort(all.begin(), all.end());
  for (std::uint64_t id = 0; id < n; ++id) {
    ASSERT_EQ(all[id], id);
  }
}

// Between rebuilds, ghosts follow their owners through forward exchange of positions; lists
// are rebuilt only once a particle has moved more than half the skin.
TEST(Engine, VerletSkinRebuildsOnlyWhenNeeded) {
  EngineSettings settings;
  settings.skin_fraction = 0.2;
  Engine engine(MPI_COMM_WORLD, settings);
  const double support = 0.05;
  engine.add_species(Species::kFilm, test_registry(), support);
  fill_slab(engine, Species::kFilm, 8000);
  engine.distribute();
  const auto builds0 = engine.statistics().neighbor_builds;
  ParticleSet& p = engine.particles(Species::kFilm);
  const FieldId x = p.fields().require("position");
  // Shift everything by 0.4 of the half skin: no rebuild, ghost positions follow.
  const double shift = 0.4 * 0.5 * settings.skin_fraction * support;
  for (size_t i = 0; i < p.n_owned(); ++i) p.data(x)[3 * i] += shift;
  engine.positions_moved(Species::kFilm);
  EXPECT_EQ(engine.statistics().neighbor_builds, builds0);
  for (size_t g = p.n_owned(); g < p.n_total(); ++g)
    ASSERT_EQ(p.data(x)[3 * g], position_of(Species::kFilm, p.ids()[g])[0] + shift);
  // Twice more: now past half the skin, a rebuild follows.
  for (int rep = 0; rep < 2; ++rep) {
    for (size_t i = 0; i < p.n_owned(); ++i) p.data(x)[3 * i] += shift;
    engine.positions_moved(Species::kFilm);
  }
  EXPECT_EQ(engine.statistics().neighbor_builds, builds0 + 1);
}

// Moves that cross the support but stay inside half the skin: no rebuild, and every film list is
// re-partitioned by the new distances (inside the support first, then the rest, each ascending
// id) at any rank count.
TEST(Engine, FilmPrefixFollowsUnevenMovesWithoutRebuild) {
  EngineSettings settings;
  settings.skin_fraction = 0.2;
  Engine engine(MPI_COMM_WORLD, settings);
  const double support = 0.05;
  const std::uint64_t n = 8000;
  engine.add_species(Species::kFilm, test_registry(), support);
  fill_slab(engine, Species::kFilm, n);
  engine.distribute();
  const auto builds0 = engine.statistics().neighbor_builds;
  ParticleSet& p = engine.particles(Species::kFilm);
  const FieldId x = p.fields().require("position");
  // Each particle moves by its own id-keyed offset, |d| <= 0.4 of the half skin.
  const double step = 0.4 * 0.5 * settings.skin_fraction * support / std::sqrt(3.0);
  CounterRandom random(99);
  const auto moved = [&](std::uint64_t id) {
    auto pos = position_of(Species::kFilm, id);
    for (int k = 0; k < 3; ++k) pos[static_cast<size_t>(k)] += step * (2 * random.uniform(id, 0, RandomStream::kTest, 3 + k) - 1);
    return pos;
  };
  for (size_t i = 0; i < p.n_owned(); ++i) {
    const auto pos = moved(p.ids()[i]);
    std::copy(pos.begin(), pos.end(), p.data(x) + 3 * i);
  }
  engine.positions_moved(Species::kFilm);
  ASSERT_EQ(engine.statistics().neighbor_builds, builds0);
  const NeighborList& list = engine.neighbors(Species::kFilm);
  std::uint64_t crossed = 0;  // candidates whose side of the support changed with the move
  for (size_t i = 0; i < p.n_owned(); i += 7) {
    const std::uint64_t id = p.ids()[i];
    const auto xi = moved(id);
    const auto inside_now = [&](std::uint64_t j) {
      const auto xj = moved(j);
      const double dx = xj[0] - xi[0], dy = xj[1] - xi[1], dz = xj[2] - xi[2];
      return dx * dx + dy * dy + dz * dz < support * support;  // the film rule's own expression
    };
    std::vector<std::uint64_t> inside, outside;
    const std::vector<std::uint64_t> before = brute_force_neighbors(Species::kFilm, id, n, support);
    for (std::uint64_t j : brute_force_neighbors(Species::kFilm, id, n, engine.list_radius(Species::kFilm))) {
      const bool now = inside_now(j);
      (now ? inside : outside).push_back(j);
      crossed += now != std::binary_search(before.begin(), before.end(), j);
    }
    std::vector<std::uint64_t> expected = inside, got;
    expected.insert(expected.end(), outside.begin(), outside.end());
    for (std::uint32_t j : list.of(i)) got.push_back(p.ids()[j]);
    ASSERT_EQ(got, expected) << "particle id " << id;
    ASSERT_EQ(list.within(i, support).size(), inside.size()) << "particle id " << id;
  }
  std::uint64_t all = 0;
  MPI_Allreduce(&crossed, &all, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_GT(all, 0u) << "no candidate crossed the support: the test would not see a stale prefix";
}

// The list offsets are 32-bit (memory per particle): a rank's lists may hold up to 2^32 − 1
// candidates, and the builders refuse more with an error that says what to do.
TEST(NeighborList, OffsetsAre32BitAndTheTotalIsChecked) {
  static_assert(std::is_same_v<decltype(NeighborList::offset)::value_type, std::uint32_t>);
  EXPECT_NO_THROW(check_neighbor_total(kMaxNeighborEntries, 1000, "neighbour search"));
  try {
    check_neighbor_total(kMaxNeighborEntries + 1, 1000, "neighbour search");
    ADD_FAILURE() << "2^32 candidates accepted";
  } catch (const std::length_error& e) {
    EXPECT_NE(std::string(e.what()).find("more than 2^32 - 1 candidates; run on more ranks"), std::string::npos) << e.what();
  }
}

// 16-bit storage (neighbor_list.hpp): a row whose candidates span at most 65,535 indices is a
// base + deltas, a wider one keeps 32-bit entries; either way of(), within(), decode(), to_csr()
// and the partition give back exactly the candidates in their order.
TEST(NeighborList, CompactAndWideRowsGiveBackTheirCandidates) {
  const std::vector<std::vector<std::uint32_t>> rows = {
      {3, 20, 70003},                                           // span 70,000: wide
      {100000, 100001, 100000 + 65535},                         // span 65,535 exactly: compact
      {},                                                       // no candidates
      {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17}};  // 17: two vectors and a tail
  std::vector<std::uint32_t> offset{0}, index;
  for (const auto& r : rows) {
    index.insert(index.end(), r.begin(), r.end());
    offset.push_back(static_cast<std::uint32_t>(index.size()));
  }
  NeighborList list = NeighborList::from_csr(offset, index);
  ASSERT_EQ(list.n_particles(), rows.size());
  EXPECT_EQ(list.total(), index.size());
  EXPECT_TRUE(list.is_wide(0));
  EXPECT_FALSE(list.is_wide(1));
  EXPECT_FALSE(list.is_wide(3));
  EXPECT_EQ(list.index_extent, 100000u + 65535u + 1u);
  EXPECT_EQ(largest_neighbor_index(list), 100000u + 65535u);
  std::vector<std::uint32_t> copy;
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto span = list.of(i);
    EXPECT_EQ(std::vector<std::uint32_t>(span.begin(), span.end()), rows[i]) << "row " << i;
    const auto all = list.within(i, 1.0);  // unpartitioned: the whole row
    EXPECT_EQ(std::vector<std::uint32_t>(all.begin(), all.end()), rows[i]) << "row " << i;
    list.decode(i, copy);
    EXPECT_EQ(copy, rows[i]) << "row " << i;
  }
  std::vector<std::uint32_t> offset2, index2;
  list.to_csr(offset2, index2);
  EXPECT_EQ(offset2, offset);
  EXPECT_EQ(index2, index);

  // Partition at radius 1 (ids = indices): particle 0 at the origin with 20 and 70003 inside, 3
  // outside; particle 3 at (10, 0, 0) with its odd candidates inside (3 itself at distance 0).
  // Both runs ascending.
  const size_t n_local = 100000 + 65536;
  std::vector<double> x(3 * n_local, 50.0);
  std::vector<std::uint64_t> ids(n_local);
  std::iota(ids.begin(), ids.end(), std::uint64_t{0});
  x[0] = x[1] = x[2] = 0.0;
  for (std::uint32_t j : {20u, 70003u}) x[3 * j] = 0.5, x[3 * j + 1] = x[3 * j + 2] = 0.0;
  x[9] = 10.0, x[10] = x[11] = 0.0;
  for (std::uint32_t j : rows[3])
    if (j != 3 && j % 2 == 1) x[3 * j] = 10.25, x[3 * j + 1] = x[3 * j + 2] = 0.0;
  partition_active(list, x.data(), ids, 1.0);
  const auto p0 = list.of(0);
  EXPECT_EQ(std::vector<std::uint32_t>(p0.begin(), p0.end()), (std::vector<std::uint32_t>{20, 70003, 3}));
  EXPECT_EQ(list.within(0, 1.0).size(), 2u);
  const auto p3 = list.of(3);
  EXPECT_EQ(std::vector<std::uint32_t>(p3.begin(), p3.end()),
            (std::vector<std::uint32_t>{1, 3, 5, 7, 9, 11, 13, 15, 17, 2, 4, 6, 8, 10, 12, 14, 16}));
  EXPECT_EQ(list.within(3, 1.0).size(), 9u);
  EXPECT_EQ(list.index_extent, 100000u + 65535u + 1u);  // kept by the partition
}

// state_version changes with every call that may change a species' state (written fields, moved
// positions, added/removed particles, rebuilds), on every rank alike, and not with what leaves
// the state alone (ghost updates, reductions), nor with another species' changes.
TEST(Engine, StateVersionFollowsStateChanges) {
  Engine engine(MPI_COMM_WORLD, EngineSettings{});
  engine.add_species(Species::kFilm, test_registry(), 0.05);
  engine.add_species(Species::kBulk, test_registry(), 0.06);
  fill_slab(engine, Species::kFilm, 4000);
  fill_slab(engine, Species::kBulk, 4000);
  engine.distribute();
  const Species film = Species::kFilm;
  ParticleSet& p = engine.particles(film);
  const FieldId tag = p.fields().require("tag"), scratch = p.fields().require("scratch");
  std::uint64_t v = engine.state_version(film);
  const auto changed = [&] {
    const std::uint64_t now = engine.state_version(film);
    const bool differs = now != v;
    v = now;
    return differs;
  };
  const FieldId reads[] = {tag, scratch};
  engine.update_ghosts(film, reads);
  engine.max(1.0);
  EXPECT_FALSE(changed()) << "ghost updates and reductions leave the state alone";
  engine.mark_written(film, std::span<const FieldId>(&scratch, 1));
  EXPECT_TRUE(changed()) << "mark_written";
  engine.mark_written(film, {});
  EXPECT_FALSE(changed()) << "mark_written of no field";
  engine.mark_written(Species::kBulk, std::span<const FieldId>(&scratch, 1));
  engine.positions_moved(Species::kBulk);
  EXPECT_FALSE(changed()) << "the other species";
  engine.positions_moved(film);  // no move: no rebuild, still a new version
  EXPECT_TRUE(changed()) << "positions_moved";
  engine.particles_changed(film);
  EXPECT_TRUE(changed()) << "particles_changed";
  engine.distribute();
  EXPECT_TRUE(changed()) << "distribute";
  // Every rank took the same calls: the same version everywhere.
  const double mine = static_cast<double>(v);
  EXPECT_EQ(engine.max(mine), mine);
  EXPECT_EQ(engine.min(mine), mine);
}
