// Checkpoint round trips at any reader rank count, integrity checks, and file management.
#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io_test_util.hpp"

namespace tfsph {
namespace {

namespace fs = std::filesystem;
using test::rank_of;
using test::size_of;

constexpr std::uint64_t kFilmCount = 1001;  // not a multiple of 2 or 3: uneven slabs
constexpr std::uint64_t kBulkCount = 37;

CheckpointMeta make_meta(std::uint64_t step) {
  CheckpointMeta meta;
  meta.step = step;
  meta.time = 0.1 * static_cast<double>(step) + 1.0 / 3.0;
  meta.dt = 1.25e-5;
  meta.next_frame = 17;
  meta.next_free_id = {{Species::kFilm, test::species_id(Species::kFilm, kFilmCount)},
                       {Species::kBulk, test::species_id(Species::kBulk, kBulkCount)}};
  meta.rng_seed = 0xfeedfacecafebeefULL;
  meta.bubble_gas_constants = {1.5e3, -0.0, 2.5e-300};
  // Larger than HDF5's 64 KiB limit for compact attributes, with UTF-8 and line breaks.
  meta.deck_yaml = "# γ₀ in N/m\nfilm:\n  surface_tension: 0.07\n";
  while (meta.deck_yaml.size() < 100000) meta.deck_yaml += "# padding line for a long deck\n";
  meta.physics_hash = "3f2a9c1d";
  meta.extra_scalars = {{"emitter_timer_s", 0.25}, {"vortex_seed_count", 3.0}};
  meta.extra_arrays = {{"replenish_timers_s", {0.5, 1.0 / 7.0}}, {"empty_array", {}}};
  return meta;
}

void expect_meta_equal(const CheckpointMeta& a, const CheckpointMeta& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(test::same_bits(a.time, b.time));
  EXPECT_TRUE(test::same_bits(a.dt, b.dt));
  EXPECT_EQ(a.next_frame, b.next_frame);
  EXPECT_EQ(a.next_free_id, b.next_free_id);
  EXPECT_EQ(a.rng_seed, b.rng_seed);
  ASSERT_EQ(a.bubble_gas_constants.size(), b.bubble_gas_constants.size());
  for (std::size_t i = 0; i < a.bubble_gas_constants.size(); ++i)
    EXPECT_TRUE(test::same_bits(a.bubble_gas_constants[i], b.bubble_gas_constants[i]));
  EXPECT_EQ(a.deck_yaml, b.deck_yaml);
  EXPECT_EQ(a.physics_hash, b.physics_hash);
  EXPECT_EQ(a.extra_scalars, b.extra_scalars);
  EXPECT_EQ(a.extra_arrays, b.extra_arrays);
}

// Write film + bulk held by the ranks of `comm`.
void write_known(MPI_Comm comm, const std::string& directory, std::uint64_t step, int keep = 3,
                 std::uint64_t bulk_count = kBulkCount) {
  ParticleSet film = test::make_species(comm, Species::kFilm, kFilmCount);
  ParticleSet bulk = test::make_species(comm, Species::kBulk, bulk_count);
  write_checkpoint(comm, directory, {&film, &bulk}, make_meta(step), keep);
}

// What a reader on `comm` got must be an even slab, bit-identical to the known values, and the
// union over ranks must be every particle exactly once.
void expect_read_back(MPI_Comm comm, const ParticleSet& set, std::uint64_t total) {
  const int rank = rank_of(comm), size = size_of(comm);
  const std::uint64_t even = total / static_cast<std::uint64_t>(size) +
                             (static_cast<std::uint64_t>(rank) < total % static_cast<std::uint64_t>(size) ? 1 : 0);
  EXPECT_EQ(set.n_owned(), even);
  EXPECT_EQ(set.n_ghost(), 0u);
  int mismatches = 0;
  for (std::size_t i = 0; i < set.n_owned(); ++i) {
    const std::uint64_t id = set.ids()[i];
    for (int f = 0; f < set.fields().size(); ++f) {
      const FieldSpec& spec = set.fields().spec(f);
      for (int k = 0; k < spec.components; ++k) {
        const double got = set.field(f)[i * static_cast<std::size_t>(spec.components) + static_cast<std::size_t>(k)];
        const double want = spec.has(kCheckpointed) ? test::known_value(id, f, k) : 0.0;
        if (!test::same_bits(got, want) && ++mismatches < 5)
          ADD_FAILURE() << spec.name << "[" << k << "] of id " << id << ": " << got << " != " << want;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  // Union of ids, sorted, on rank 0.
  int local = static_cast<int>(set.n_owned());
  std::vector<int> counts(static_cast<std::size_t>(size)), displacements(static_cast<std::size_t>(size), 0);
  MPI_Gather(&local, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  for (int r = 1; r < size; ++r) displacements[static_cast<std::size_t>(r)] = displacements[static_cast<std::size_t>(r - 1)] + counts[static_cast<std::size_t>(r - 1)];
  std::vector<std::uint64_t> all(rank == 0 ? total : 0);
  MPI_Gatherv(set.ids().data(), local, MPI_UINT64_T, all.data(), counts.data(), displacements.data(), MPI_UINT64_T, 0,
              comm);
  if (rank == 0) {
    std::sort(all.begin(), all.end());
    std::vector<std::uint64_t> expected(total);
    for (std::uint64_t k = 0; k < total; ++k) expected[k] = test::species_id(set.species(), k);
    EXPECT_EQ(all, expected);
  }
}

CheckpointData read_known(MPI_Comm comm, const std::string& path, std::uint64_t bulk_count = kBulkCount) {
  ParticleSet film(Species::kFilm, test::film_registry());
  ParticleSet bulk(Species::kBulk, test::bulk_registry());
  CheckpointData data = read_checkpoint(comm, path, {&film, &bulk});
  expect_read_back(comm, film, kFilmCount);
  expect_read_back(comm, bulk, bulk_count);
  return data;
}

// Run `body(sub)` on a communicator of the first `n` ranks of `comm` (others wait).
void on_first_ranks(MPI_Comm comm, int n, const std::function<void(MPI_Comm)>& body) {
  MPI_Comm sub = MPI_COMM_NULL;
  MPI_Comm_split(comm, rank_of(comm) < n ? 0 : MPI_UNDEFINED, rank_of(comm), &sub);
  if (sub != MPI_COMM_NULL) {
    body(sub);
    MPI_Comm_free(&sub);
  }
  MPI_Barrier(comm);
}

std::string latest_pointer(const std::string& directory) {
  std::ifstream in(directory + "/latest");
  std::string line;
  std::getline(in, line);
  return line;
}

std::vector<std::string> files_in(const std::string& directory) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Checkpoint, RoundTripOnSameRanks) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "round_trip");
  write_known(MPI_COMM_WORLD, dir, 120);
  const CheckpointData data = read_known(MPI_COMM_WORLD, dir + "/checkpoint_000000120.h5");
  expect_meta_equal(data.meta, make_meta(120));
  EXPECT_EQ(data.writer_ranks, size_of(MPI_COMM_WORLD));
  EXPECT_EQ(data.format_version, 1);
  EXPECT_EQ(data.code_version, std::string(TFSPH_GIT_VERSION));
  EXPECT_EQ(data.global_count.at(Species::kFilm), kFilmCount);
  EXPECT_EQ(data.global_count.at(Species::kBulk), kBulkCount);
}

TEST(Checkpoint, ReadOnFewerRanksThanWrote) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "fewer_readers");
  write_known(MPI_COMM_WORLD, dir, 7);
  const int size = size_of(MPI_COMM_WORLD);
  for (int readers = 1; readers < size; ++readers)
    on_first_ranks(MPI_COMM_WORLD, readers, [&](MPI_Comm sub) { read_known(sub, dir + "/checkpoint_000000007.h5"); });
}

TEST(Checkpoint, ReadOnMoreRanksThanWrote) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "more_readers");
  // One rank writes everything, all ranks read.
  on_first_ranks(MPI_COMM_WORLD, 1, [&](MPI_Comm sub) { write_known(sub, dir, 8); });
  const CheckpointData data = read_known(MPI_COMM_WORLD, dir + "/checkpoint_000000008.h5");
  EXPECT_EQ(data.writer_ranks, 1);
}

TEST(Checkpoint, EmptySpeciesRoundTrips) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "empty_species");
  write_known(MPI_COMM_WORLD, dir, 3, 3, 0);
  const CheckpointData data = read_known(MPI_COMM_WORLD, dir + "/checkpoint_000000003.h5", 0);
  EXPECT_EQ(data.global_count.at(Species::kBulk), 0u);
}

// The stored checksum is a property of the particle data alone: recomputed serially over all
// particles it must match what np ranks stored.
TEST(Checkpoint, ChecksumIndependentOfRankCount) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "checksum");
  write_known(MPI_COMM_WORLD, dir, 1);
  if (rank_of(MPI_COMM_WORLD) != 0) return;
  ParticleSet film(Species::kFilm, test::film_registry());
  film.resize_owned(kFilmCount);
  for (std::uint64_t k = 0; k < kFilmCount; ++k) {
    film.ids()[k] = test::species_id(Species::kFilm, k);
    test::fill_known(film, k);
  }
  hid_t file = H5Fopen((dir + "/checkpoint_000000001.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* name : {"velocity", "half_thickness"}) {
    const FieldId f = film.fields().require(name);
    hid_t dataset = H5Dopen2(file, (std::string("film/") + name).c_str(), H5P_DEFAULT);
    hid_t attribute = H5Aopen(dataset, "checksum", H5P_DEFAULT);
    std::uint64_t stored = 0;
    ASSERT_GE(H5Aread(attribute, H5T_NATIVE_UINT64, &stored), 0);
    H5Aclose(attribute);
    H5Dclose(dataset);
    EXPECT_EQ(stored, checkpoint_checksum(film.ids().data(), film.data(f), kFilmCount, film.fields().spec(f).components))
        << name;
  }
  H5Fclose(file);
}

TEST(Checkpoint, KeepsNewestAndPointsLatest) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "keep");
  for (std::uint64_t step = 1; step <= 5; ++step) write_known(MPI_COMM_WORLD, dir, step, 2);
  if (rank_of(MPI_COMM_WORLD) == 0) {
    EXPECT_EQ(files_in(dir), (std::vector<std::string>{"checkpoint_000000004.h5", "checkpoint_000000005.h5", "latest"}));
    EXPECT_EQ(latest_pointer(dir), "checkpoint_000000005.h5");
  }
  EXPECT_EQ(resolve_checkpoint_path("latest", dir), dir + "/checkpoint_000000005.h5");
  EXPECT_EQ(resolve_checkpoint_path("/some/where/x.h5", dir), "/some/where/x.h5");
  const CheckpointData data = read_known(MPI_COMM_WORLD, resolve_checkpoint_path("latest", dir));
  EXPECT_EQ(data.meta.step, 5u);
  MPI_Barrier(MPI_COMM_WORLD);
}

// After a restart from an older checkpoint, the abandoned run's later checkpoints are left
// alone and `latest` points at the new one.
TEST(Checkpoint, RestartFromOlderLeavesLaterOnes) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "older_restart");
  for (std::uint64_t step : {100, 200, 300}) write_known(MPI_COMM_WORLD, dir, step, 3);
  write_known(MPI_COMM_WORLD, dir, 150, 2);
  if (rank_of(MPI_COMM_WORLD) == 0) {
    EXPECT_EQ(files_in(dir), (std::vector<std::string>{"checkpoint_000000100.h5", "checkpoint_000000150.h5",
                                                       "checkpoint_000000200.h5", "checkpoint_000000300.h5", "latest"}));
    EXPECT_EQ(latest_pointer(dir), "checkpoint_000000150.h5");
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

// A run killed while writing leaves a partial .tmp (and possibly latest.tmp): the previous
// checkpoint and `latest` stay usable and the next write cleans the leftovers up.
TEST(Checkpoint, InterruptedWriteLeavesPreviousIntact) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "interrupted");
  write_known(MPI_COMM_WORLD, dir, 10);
  if (rank_of(MPI_COMM_WORLD) == 0) {
    fs::copy_file(dir + "/checkpoint_000000010.h5", dir + "/checkpoint_000000020.h5.tmp");
    fs::resize_file(dir + "/checkpoint_000000020.h5.tmp", fs::file_size(dir + "/checkpoint_000000010.h5") / 3);
    std::ofstream(dir + "/latest.tmp") << "checkpoint_000000020.h5\n";
  }
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_EQ(resolve_checkpoint_path("latest", dir), dir + "/checkpoint_000000010.h5");
  EXPECT_EQ(read_known(MPI_COMM_WORLD, resolve_checkpoint_path("latest", dir)).meta.step, 10u);
  write_known(MPI_COMM_WORLD, dir, 30, 5);
  if (rank_of(MPI_COMM_WORLD) == 0) {
    EXPECT_EQ(files_in(dir), (std::vector<std::string>{"checkpoint_000000010.h5", "checkpoint_000000030.h5", "latest"}));
  }
  EXPECT_EQ(read_known(MPI_COMM_WORLD, resolve_checkpoint_path("latest", dir)).meta.step, 30u);
}

// Flip bytes inside one dataset's data, found through HDF5 (contiguous layout).
void corrupt_dataset(const std::string& path, const std::string& dataset_path, std::uint64_t byte_offset) {
  hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  hid_t dataset = H5Dopen2(file, dataset_path.c_str(), H5P_DEFAULT);
  ASSERT_GE(dataset, 0);
  const haddr_t offset = H5Dget_offset(dataset);
  H5Dclose(dataset);
  H5Fclose(file);
  ASSERT_NE(offset, HADDR_UNDEF);
  std::FILE* raw = std::fopen(path.c_str(), "r+b");
  ASSERT_NE(raw, nullptr);
  std::fseek(raw, static_cast<long>(offset + byte_offset), SEEK_SET);
  unsigned char bytes[3] = {0, 0, 0};
  ASSERT_EQ(std::fread(bytes, 1, 3, raw), 3u);
  for (auto& b : bytes) b ^= 0x5a;
  std::fseek(raw, static_cast<long>(offset + byte_offset), SEEK_SET);
  ASSERT_EQ(std::fwrite(bytes, 1, 3, raw), 3u);
  std::fclose(raw);
}

TEST(Checkpoint, CorruptedDataFailsChecksum) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "corrupted");
  write_known(MPI_COMM_WORLD, dir, 1);
  const std::string path = dir + "/checkpoint_000000001.h5";
  if (rank_of(MPI_COMM_WORLD) == 0) corrupt_dataset(path, "film/velocity", 8 * 3 * 500 + 5);
  MPI_Barrier(MPI_COMM_WORLD);
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { read_known(MPI_COMM_WORLD, path); },
      "checkpoint '" + path + "': dataset film/velocity fails its checksum (file corrupted)");

  write_known(MPI_COMM_WORLD, dir, 2);
  const std::string second = dir + "/checkpoint_000000002.h5";
  if (rank_of(MPI_COMM_WORLD) == 0) corrupt_dataset(second, "bulk/id", 8 * 20);
  MPI_Barrier(MPI_COMM_WORLD);
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { read_known(MPI_COMM_WORLD, second); }, "dataset bulk/id fails its checksum (file corrupted)");
}

TEST(Checkpoint, TruncatedFileIsAClearError) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "truncated");
  write_known(MPI_COMM_WORLD, dir, 1);
  const std::string path = dir + "/checkpoint_000000001.h5";
  if (rank_of(MPI_COMM_WORLD) == 0) fs::resize_file(path, fs::file_size(path) / 2);
  MPI_Barrier(MPI_COMM_WORLD);
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { read_known(MPI_COMM_WORLD, path); },
      "checkpoint '" + path + "': truncated or not an HDF5 file");
  // A file that is not HDF5 at all.
  const std::string text = dir + "/notes.h5";
  if (rank_of(MPI_COMM_WORLD) == 0) std::ofstream(text) << "this is not HDF5\n";
  MPI_Barrier(MPI_COMM_WORLD);
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { read_known(MPI_COMM_WORLD, text); }, "checkpoint '" + text + "': truncated or not an HDF5 file");
}

TEST(Checkpoint, ForeignHdf5FileIsRejected) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "foreign");
  const std::string untagged = dir + "/untagged.h5", other = dir + "/other_format.h5";
  if (rank_of(MPI_COMM_WORLD) == 0) {
    // An HDF5 file with data but no format tag, and one tagged as something else.
    for (const std::string& path : {untagged, other}) {
      hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
      const hsize_t n = 4;
      hid_t space = H5Screate_simple(1, &n, nullptr);
      hid_t dataset = H5Dcreate2(file, "velocity", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      const double values[4] = {1, 2, 3, 4};
      H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
      if (path == other) {
        hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, 8);
        hid_t scalar = H5Screate(H5S_SCALAR);
        hid_t attribute = H5Acreate2(file, "format", type, scalar, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(attribute, type, "lammps!!");
        H5Aclose(attribute);
        H5Sclose(scalar);
        H5Tclose(type);
      }
      H5Dclose(dataset);
      H5Sclose(space);
      H5Fclose(file);
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
  for (const std::string& path : {untagged, other})
    test::expect_error_everywhere(
        MPI_COMM_WORLD, [&] { read_known(MPI_COMM_WORLD, path); }, "'" + path + "' is not a tfsph checkpoint");
}

TEST(Checkpoint, MissingFileAndPointer) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "missing");
  const std::string path = dir + "/checkpoint_000000999.h5";
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { read_known(MPI_COMM_WORLD, path); }, "checkpoint '" + path + "': file not found");
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { (void)resolve_checkpoint_path("latest", dir); }, "no checkpoint to restart from");
}

TEST(Checkpoint, FieldMismatchNamesTheFields) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "mismatch");
  write_known(MPI_COMM_WORLD, dir, 1);
  const std::string path = dir + "/checkpoint_000000001.h5";
  // This "build" lost `surfactant` and gained `vorticity`.
  FieldRegistry changed;
  changed.declare({"position", 3, kStateField, "m", ""});
  changed.declare({"velocity", 3, kStateField, "m/s", ""});
  changed.declare({"half_thickness", 1, kStateField, "m", ""});
  changed.declare({"vorticity", 1, kStateField, "1/s", ""});
  test::expect_error_everywhere(
      MPI_COMM_WORLD,
      [&] {
        ParticleSet film(Species::kFilm, changed);
        ParticleSet bulk(Species::kBulk, test::bulk_registry());
        read_checkpoint(MPI_COMM_WORLD, path, {&film, &bulk});
      },
      "species film does not match this build; fields in the file but not declared as checkpointed: surfactant; "
      "checkpointed fields missing from the file: vorticity");
  test::expect_error_everywhere(
      MPI_COMM_WORLD,
      [&] {
        ParticleSet film(Species::kFilm, test::film_registry());
        read_checkpoint(MPI_COMM_WORLD, path, {&film});
      },
      "holds species 'bulk', which this run does not have");
}

TEST(Checkpoint, BadWriteArgumentsFailEverywhere) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "bad_write");
  ParticleSet film = test::make_species(MPI_COMM_WORLD, Species::kFilm, 10);
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { write_checkpoint(MPI_COMM_WORLD, dir, {&film}, make_meta(1), 0); }, "keep must be at least 1");
  CheckpointMeta no_ids = make_meta(1);
  no_ids.next_free_id.clear();
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { write_checkpoint(MPI_COMM_WORLD, dir, {&film}, no_ids, 1); },
      "next_free_id has no entry for species 'film'");
  // The "directory" is an existing regular file.
  const std::string blocker = dir + "/a_file";
  if (rank_of(MPI_COMM_WORLD) == 0) std::ofstream(blocker) << "x";
  MPI_Barrier(MPI_COMM_WORLD);
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { write_checkpoint(MPI_COMM_WORLD, blocker, {&film}, make_meta(1), 1); },
      "cannot create directory");
}

}  // namespace
}  // namespace tfsph
