// Frame files: datasets, shapes, float32 values, field selection, and frames.xmf bookkeeping.
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/frame_writer.hpp"
#include "io_test_util.hpp"

namespace tfsph {
namespace {

namespace fs = std::filesystem;
using test::rank_of;
using test::size_of;

constexpr std::uint64_t kFilmCount = 50;
constexpr std::uint64_t kBulkCount = 20;

struct Dataset {
  std::vector<std::uint64_t> shape;
  H5T_class_t type_class = H5T_NO_CLASS;
  std::size_t type_size = 0;
  H5T_sign_t sign = H5T_SGN_ERROR;
  std::vector<double> values;  // converted to double by HDF5
  std::vector<std::uint64_t> integers;
};

// Serial read of a whole dataset, or nullopt when absent.
std::optional<Dataset> read_dataset(hid_t file, const std::string& path) {
  if (H5Lexists(file, path.substr(0, path.find('/')).c_str(), H5P_DEFAULT) <= 0) return std::nullopt;
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) return std::nullopt;
  hid_t dataset = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (dataset < 0) return std::nullopt;
  Dataset d;
  hid_t space = H5Dget_space(dataset);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  d.shape.assign(dims.begin(), dims.end());
  hid_t type = H5Dget_type(dataset);
  d.type_class = H5Tget_class(type);
  d.type_size = H5Tget_size(type);
  if (d.type_class == H5T_INTEGER) d.sign = H5Tget_sign(type);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (d.type_class == H5T_INTEGER) {
    d.integers.resize(static_cast<std::size_t>(n));
    H5Dread(dataset, H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.integers.data());
  } else {
    d.values.resize(static_cast<std::size_t>(n));
    H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data());
  }
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(dataset);
  return d;
}

double read_root_double(hid_t file, const char* name) {
  double value = -1;
  hid_t attribute = H5Aopen(file, name, H5P_DEFAULT);
  H5Aread(attribute, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(attribute);
  return value;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// Check one species group of a frame against the known values.
void expect_species(hid_t file, Species s, std::uint64_t total, std::size_t float_size,
                    const std::vector<std::string>& fields, const std::vector<std::string>& absent) {
  const std::string group = species_name(s);
  const FieldRegistry registry = s == Species::kFilm ? test::film_registry() : test::bulk_registry();
  auto ids = read_dataset(file, group + "/id");
  ASSERT_TRUE(ids) << group;
  EXPECT_EQ(ids->shape, (std::vector<std::uint64_t>{total}));
  EXPECT_EQ(ids->type_class, H5T_INTEGER);
  EXPECT_EQ(ids->type_size, 8u);
  EXPECT_EQ(ids->sign, H5T_SGN_NONE);
  std::vector<std::uint64_t> sorted = ids->integers;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint64_t k = 0; k < total; ++k) EXPECT_EQ(sorted[k], test::species_id(s, k));

  auto connectivity = read_dataset(file, group + "/connectivity");
  ASSERT_TRUE(connectivity);
  EXPECT_EQ(connectivity->type_size, 8u);
  EXPECT_EQ(connectivity->sign, H5T_SGN_2);
  for (std::uint64_t i = 0; i < total; ++i) EXPECT_EQ(connectivity->integers[i], i);

  auto owner = read_dataset(file, group + "/owner_rank");
  ASSERT_TRUE(owner);
  for (std::uint64_t r : owner->integers) EXPECT_LT(r, static_cast<std::uint64_t>(size_of(MPI_COMM_WORLD)));

  for (const auto& name : fields) {
    auto d = read_dataset(file, group + "/" + name);
    ASSERT_TRUE(d) << group << "/" << name;
    const FieldId f = registry.require(name);
    const int c = registry.spec(f).components;
    const std::vector<std::uint64_t> shape =
        c == 1 ? std::vector<std::uint64_t>{total} : std::vector<std::uint64_t>{total, static_cast<std::uint64_t>(c)};
    EXPECT_EQ(d->shape, shape) << name;
    EXPECT_EQ(d->type_class, H5T_FLOAT) << name;
    EXPECT_EQ(d->type_size, float_size) << name;
    int mismatches = 0;
    for (std::uint64_t i = 0; i < total; ++i)
      for (int k = 0; k < c; ++k) {
        const double exact = test::known_value(ids->integers[i], f, k);
        // float32 output is the value rounded once to float (1e300 overflows to inf, as a
        // float conversion must); float64 output is bit-exact.
        double want = exact;
        if (float_size == 4)
          want = std::fabs(exact) > std::numeric_limits<float>::max() ? std::copysign(INFINITY, exact)
                                                                      : static_cast<double>(static_cast<float>(exact));
        if (!test::same_bits(d->values[i * static_cast<std::uint64_t>(c) + static_cast<std::uint64_t>(k)], want))
          ++mismatches;
      }
    EXPECT_EQ(mismatches, 0) << name;
  }
  for (const auto& name : absent) EXPECT_FALSE(read_dataset(file, group + "/" + name)) << name << " should be absent";
}

TEST(FrameWriter, WritesFloat32FramesAndSeries) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "frames");
  ParticleSet film = test::make_species(MPI_COMM_WORLD, Species::kFilm, kFilmCount);
  ParticleSet no_bulk = test::make_species(MPI_COMM_WORLD, Species::kBulk, 0);
  ParticleSet bulk = test::make_species(MPI_COMM_WORLD, Species::kBulk, kBulkCount);
  FrameWriter writer(dir, FrameSettings{});
  writer.write(MPI_COMM_WORLD, 0, 0.0, 0, {&film, &no_bulk});
  writer.write(MPI_COMM_WORLD, 1, 0.125, 40, {&film, &bulk});
  if (rank_of(MPI_COMM_WORLD) == 0) {
    hid_t file = H5Fopen((dir + "/frame_000000.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_EQ(read_root_double(file, "time"), 0.0);
    expect_species(file, Species::kFilm, kFilmCount, 4, {"position", "velocity", "half_thickness", "surfactant", "colour"},
                   {"pressure_scratch"});
    EXPECT_LE(H5Lexists(file, "bulk", H5P_DEFAULT), 0) << "an empty species is skipped";
    H5Fclose(file);
    file = H5Fopen((dir + "/frame_000001.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_EQ(read_root_double(file, "time"), 0.125);
    EXPECT_EQ(read_root_double(file, "step"), 40.0);
    EXPECT_EQ(read_root_double(file, "frame_index"), 1.0);
    expect_species(file, Species::kBulk, kBulkCount, 4, {"position", "velocity", "density"}, {});
    H5Fclose(file);
    const std::string xmf = read_text(dir + "/frames.xmf");
    EXPECT_EQ(count_of(xmf, "CollectionType=\"Temporal\""), 2u);
    EXPECT_EQ(count_of(xmf, "TopologyType=\"Polyvertex\""), 3u);  // film at 0 and 1, bulk at 1
    EXPECT_EQ(count_of(xmf, "frame_000000.h5:/bulk"), 0u);
    EXPECT_NE(xmf.find("<Time Value=\"0.125\"/>"), std::string::npos);
    EXPECT_FALSE(fs::exists(dir + "/frame_000001.h5.tmp"));
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(FrameWriter, SelectedFieldsAndDoublePrecision) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "frames_selected");
  ParticleSet film = test::make_species(MPI_COMM_WORLD, Species::kFilm, kFilmCount);
  FrameSettings settings;
  settings.precision = parse_output_precision("float64");
  settings.fields = {"velocity", "colour"};
  FrameWriter(dir, settings).write(MPI_COMM_WORLD, 3, 1.5, 300, {&film});
  if (rank_of(MPI_COMM_WORLD) == 0) {
    hid_t file = H5Fopen((dir + "/frame_000003.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    expect_species(file, Species::kFilm, kFilmCount, 8, {"position", "velocity", "colour"},
                   {"half_thickness", "surfactant", "pressure_scratch"});
    H5Fclose(file);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(FrameWriter, UnknownFieldListsValidNames) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "frames_unknown");
  ParticleSet film = test::make_species(MPI_COMM_WORLD, Species::kFilm, kFilmCount);
  FrameSettings settings;
  settings.fields = {"velocity", "thickness_nm"};
  FrameWriter writer(dir, settings);
  // pressure_scratch is not an output field, so it is not offered.
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { writer.write(MPI_COMM_WORLD, 0, 0.0, 0, {&film}); },
      "output.frame_fields: unknown field 'thickness_nm'; valid names: colour, half_thickness, position, surfactant, "
      "velocity");
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { (void)parse_output_precision("half"); }, "output.precision must be float32 or float64");
  if (rank_of(MPI_COMM_WORLD) == 0) {
    EXPECT_TRUE(fs::is_empty(dir));
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

// Computed output fields (FieldRegistry::declare_computed) have no stored array; the writer
// computes them for the owned particles in chunks of 4096, so 9001 particles cross chunk
// boundaries on every rank count. Values: float32 = the computed double rounded once, float64
// bit-exact; the same attributes as a stored field; a field without a compute is refused.
TEST(FrameWriter, ComputedFieldsAreComputedOnOutput) {
  constexpr std::uint64_t kCount = 9001;
  FieldRegistry registry;
  const FieldId position = registry.declare({"position", 3, kStateField, "m", "particle position"});
  const FieldId h = registry.declare({"half_thickness", 1, kStateField, "m", "half thickness"});
  const ComputedFieldId thickness = registry.declare_computed(
      {"thickness_nm", 1, kOutput, "nm", "2 h in nm"}, [h](const ParticleSet& p, size_t first, size_t count, double* out) {
        for (size_t i = 0; i < count; ++i) out[i] = 2.0 * p.data(h)[first + i] * 1e9;
      });
  registry.declare_computed({"id_pair", 2, kOutput, "1", "id and -id"},
                            [](const ParticleSet& p, size_t first, size_t count, double* out) {
                              for (size_t i = 0; i < count; ++i) {
                                out[2 * i] = static_cast<double>(p.ids()[first + i]);
                                out[2 * i + 1] = -static_cast<double>(p.ids()[first + i]);
                              }
                            });
  EXPECT_EQ(registry.size(), 2) << "computed fields are not stored fields";
  EXPECT_EQ(registry.find("thickness_nm"), -1);
  EXPECT_EQ(registry.find_computed("thickness_nm"), thickness);
  EXPECT_THROW(registry.declare({"thickness_nm", 1, kOutput, "nm", ""}), std::logic_error);
  EXPECT_THROW(registry.declare_computed({"position", 3, kOutput, "m", ""}), std::logic_error);
  EXPECT_THROW(registry.declare_computed({"x2", 1, kOutput | kGhosted, "m", ""}), std::logic_error);

  const int rank = rank_of(MPI_COMM_WORLD), size = size_of(MPI_COMM_WORLD);
  ParticleSet set(Species::kFilm, registry);
  std::vector<std::uint64_t> mine;
  for (std::uint64_t k = static_cast<std::uint64_t>(rank); k < kCount; k += static_cast<std::uint64_t>(size)) mine.push_back(k);
  set.resize_owned(mine.size());
  auto half_thickness = [](std::uint64_t id) { return 1e-7 * (1.0 + std::sin(0.37 * static_cast<double>(id))) / 3.0; };
  for (size_t i = 0; i < mine.size(); ++i) {
    set.ids()[i] = mine[i];
    set.data(h)[i] = half_thickness(mine[i]);
    for (int k = 0; k < 3; ++k) set.data(position)[3 * i + static_cast<size_t>(k)] = static_cast<double>(mine[i] + k);
  }
  EXPECT_EQ(set.bytes(), mine.size() * (3 + 1 + 1) * sizeof(double)) << "no storage for computed fields";
  set.resize_ghosts(3);  // ghosts must not be computed or written

  for (const char* precision : {"float32", "float64"}) {
    const std::string dir = test::scratch_directory(MPI_COMM_WORLD, std::string("frames_computed_") + precision);
    FrameSettings settings;
    settings.precision = parse_output_precision(precision);
    FrameWriter(dir, settings).write(MPI_COMM_WORLD, 0, 0.0, 0, {&set});
    if (rank == 0) {
      hid_t file = H5Fopen((dir + "/frame_000000.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      ASSERT_GE(file, 0);
      auto ids = read_dataset(file, "film/id");
      auto t = read_dataset(file, "film/thickness_nm");
      auto pair = read_dataset(file, "film/id_pair");
      ASSERT_TRUE(ids && t && pair);
      EXPECT_EQ(t->shape, (std::vector<std::uint64_t>{kCount}));
      EXPECT_EQ(pair->shape, (std::vector<std::uint64_t>{kCount, 2}));
      EXPECT_EQ(t->type_size, std::string(precision) == "float32" ? 4u : 8u);
      int mismatches = 0;
      for (std::uint64_t i = 0; i < kCount; ++i) {
        const std::uint64_t id = ids->integers[i];
        double want = 2.0 * half_thickness(id) * 1e9;
        if (std::string(precision) == "float32") want = static_cast<double>(static_cast<float>(want));
        if (!test::same_bits(t->values[i], want)) ++mismatches;
        if (pair->values[2 * i] != static_cast<double>(id) || pair->values[2 * i + 1] != -static_cast<double>(id)) ++mismatches;
      }
      EXPECT_EQ(mismatches, 0);
      hid_t dataset = H5Dopen2(file, "film/thickness_nm", H5P_DEFAULT);
      EXPECT_GT(H5Aexists(dataset, "unit"), 0);
      EXPECT_GT(H5Aexists(dataset, "description"), 0);
      H5Dclose(dataset);
      H5Fclose(file);
      const std::string xmf = read_text(dir + "/frames.xmf");
      EXPECT_NE(xmf.find("<Attribute Name=\"thickness_nm\""), std::string::npos);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }

  // A computed field whose compute was never attached: refused on every rank, nothing written.
  FieldRegistry missing = registry;
  missing.declare_computed({"colour", 3, kOutput, "1", "interference colour"});
  ParticleSet without(Species::kFilm, missing);
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "frames_computed_missing");
  FrameWriter writer(dir, FrameSettings{});
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { writer.write(MPI_COMM_WORLD, 0, 0.0, 0, {&without}); },
      "computed field 'colour' of species film has no compute function attached");
  if (rank == 0) {
    EXPECT_TRUE(fs::is_empty(dir));
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

// A restarted run makes a new FrameWriter: frames.xmf must still list the earlier frames, and
// drop frames of the abandoned run beyond the restart point.
TEST(FrameWriter, SeriesSurvivesRestart) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "frames_restart");
  ParticleSet film = test::make_species(MPI_COMM_WORLD, Species::kFilm, kFilmCount);
  {
    FrameWriter first(dir, FrameSettings{});
    for (int frame = 0; frame < 4; ++frame) first.write(MPI_COMM_WORLD, frame, 0.5 * frame, 10 * frame, {&film});
  }
  // The killed run was writing frame 4.
  if (rank_of(MPI_COMM_WORLD) == 0) std::ofstream(dir + "/frame_000004.h5.tmp") << "partial";
  MPI_Barrier(MPI_COMM_WORLD);
  FrameWriter restarted(dir, FrameSettings{});
  restarted.write(MPI_COMM_WORLD, 2, 1.0, 20, {&film});
  if (rank_of(MPI_COMM_WORLD) == 0) {
    EXPECT_FALSE(fs::exists(dir + "/frame_000004.h5.tmp"));
    const std::string xmf = read_text(dir + "/frames.xmf");
    EXPECT_EQ(count_of(xmf, "TopologyType=\"Polyvertex\""), 3u);
    EXPECT_NE(xmf.find("frame_000000.h5:/film/position"), std::string::npos);
    EXPECT_NE(xmf.find("frame_000001.h5:/film/position"), std::string::npos);
    EXPECT_NE(xmf.find("frame_000002.h5:/film/position"), std::string::npos);
    EXPECT_EQ(xmf.find("frame_000003.h5"), std::string::npos);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

// The series the Python check (check_frame.py, run by ctest) opens: a fixed directory per rank
// count under the build tree, with film in three frames and bulk in the last two.
TEST(FrameWriter, SeriesForPythonCheck) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "python_series");
  ParticleSet film = test::make_species(MPI_COMM_WORLD, Species::kFilm, kFilmCount);
  ParticleSet no_bulk = test::make_species(MPI_COMM_WORLD, Species::kBulk, 0);
  ParticleSet bulk = test::make_species(MPI_COMM_WORLD, Species::kBulk, kBulkCount);
  FrameWriter writer(dir, FrameSettings{});
  writer.write(MPI_COMM_WORLD, 0, 0.0, 0, {&film, &no_bulk});
  writer.write(MPI_COMM_WORLD, 1, 0.04, 8, {&film, &bulk});
  writer.write(MPI_COMM_WORLD, 2, 0.08, 16, {&film, &bulk});
  if (rank_of(MPI_COMM_WORLD) == 0) {
    EXPECT_TRUE(fs::exists(dir + "/frames.xmf"));
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace
}  // namespace tfsph
