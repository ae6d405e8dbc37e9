#include "io/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/log.hpp"
#include "io/hdf5_util.hpp"

namespace tfsph {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMetaGroup = "meta";
constexpr const char* kIdDataset = "id";

// splitmix64's finaliser: a bijection on 64 bits with full avalanche.
std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

std::uint64_t double_bits(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::optional<Species> species_from_name(const std::string& name) {
  for (Species s : {Species::kFilm, Species::kBulk})
    if (name == species_name(s)) return s;
  return std::nullopt;
}

// Even contiguous slab of `total` rows for rank r of p.
std::pair<std::uint64_t, std::uint64_t> even_slab(std::uint64_t total, int rank, int size) {
  const std::uint64_t r = static_cast<std::uint64_t>(rank), p = static_cast<std::uint64_t>(size);
  const std::uint64_t base = total / p, remainder = total % p;
  const std::uint64_t begin = r * base + std::min(r, remainder);
  return {begin, base + (r < remainder ? 1 : 0)};
}

int comm_rank(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}
int comm_size(MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  return size;
}

// --- What rank 0 reads from the file before the parallel read, broadcast to all ranks. ---

struct DatasetHeader {
  std::string name;
  std::uint64_t components = 0;
  std::uint64_t checksum = 0;
};

struct SpeciesHeader {
  Species species = Species::kFilm;
  std::uint64_t count = 0;
  std::uint64_t next_free_id = 0;
  std::uint64_t id_checksum = 0;
  std::vector<DatasetHeader> fields;
};

struct FileHeader {
  CheckpointData data;
  std::vector<SpeciesHeader> species;
};

class Packer {
 public:
  void put(std::uint64_t value) { append(&value, sizeof value); }
  void put(double value) { append(&value, sizeof value); }
  void put(const std::string& text) {
    put(static_cast<std::uint64_t>(text.size()));
    append(text.data(), text.size());
  }
  void put(const std::vector<double>& values) {
    put(static_cast<std::uint64_t>(values.size()));
    append(values.data(), values.size() * sizeof(double));
  }
  std::string& bytes() { return bytes_; }

 private:
  void append(const void* data, std::size_t n) { bytes_.append(static_cast<const char*>(data), n); }
  std::string bytes_;
};

class Unpacker {
 public:
  explicit Unpacker(const std::string& bytes) : bytes_(bytes) {}
  std::uint64_t u64() {
    std::uint64_t value = 0;
    take(&value, sizeof value);
    return value;
  }
  double f64() {
    double value = 0;
    take(&value, sizeof value);
    return value;
  }
  std::string text() {
    std::string value(static_cast<std::size_t>(u64()), '\0');
    take(value.data(), value.size());
    return value;
  }
  std::vector<double> doubles() {
    std::vector<double> values(static_cast<std::size_t>(u64()));
    take(values.data(), values.size() * sizeof(double));
    return values;
  }

 private:
  void take(void* data, std::size_t n) {
    if (position_ + n > bytes_.size()) throw std::logic_error("checkpoint header: short broadcast");
    if (n > 0) std::memcpy(data, bytes_.data() + position_, n);
    position_ += n;
  }
  const std::string& bytes_;
  std::size_t position_ = 0;
};

std::string pack(const FileHeader& header) {
  Packer p;
  const CheckpointData& d = header.data;
  const CheckpointMeta& m = d.meta;
  p.put(d.code_version);
  p.put(static_cast<std::uint64_t>(d.writer_ranks));
  p.put(static_cast<std::uint64_t>(d.format_version));
  p.put(m.step);
  p.put(m.time);
  p.put(m.dt);
  p.put(static_cast<std::uint64_t>(m.next_frame));
  p.put(m.rng_seed);
  p.put(m.bubble_gas_constants);
  p.put(m.deck_yaml);
  p.put(m.physics_hash);
  p.put(static_cast<std::uint64_t>(m.extra_scalars.size()));
  for (const auto& [name, value] : m.extra_scalars) {
    p.put(name);
    p.put(value);
  }
  p.put(static_cast<std::uint64_t>(m.extra_arrays.size()));
  for (const auto& [name, values] : m.extra_arrays) {
    p.put(name);
    p.put(values);
  }
  p.put(static_cast<std::uint64_t>(header.species.size()));
  for (const auto& s : header.species) {
    p.put(static_cast<std::uint64_t>(s.species));
    p.put(s.count);
    p.put(s.next_free_id);
    p.put(s.id_checksum);
    p.put(static_cast<std::uint64_t>(s.fields.size()));
    for (const auto& f : s.fields) {
      p.put(f.name);
      p.put(f.components);
      p.put(f.checksum);
    }
  }
  return std::move(p.bytes());
}

FileHeader unpack(const std::string& bytes, const std::string& path) {
  Unpacker u(bytes);
  FileHeader header;
  CheckpointData& d = header.data;
  CheckpointMeta& m = d.meta;
  d.path = path;
  d.code_version = u.text();
  d.writer_ranks = static_cast<int>(u.u64());
  d.format_version = static_cast<int>(u.u64());
  m.step = u.u64();
  m.time = u.f64();
  m.dt = u.f64();
  m.next_frame = static_cast<std::int64_t>(u.u64());
  m.rng_seed = u.u64();
  m.bubble_gas_constants = u.doubles();
  m.deck_yaml = u.text();
  m.physics_hash = u.text();
  for (std::uint64_t n = u.u64(), i = 0; i < n; ++i) {
    std::string name = u.text();
    m.extra_scalars[name] = u.f64();
  }
  for (std::uint64_t n = u.u64(), i = 0; i < n; ++i) {
    std::string name = u.text();
    m.extra_arrays[name] = u.doubles();
  }
  for (std::uint64_t n = u.u64(), i = 0; i < n; ++i) {
    SpeciesHeader s;
    s.species = static_cast<Species>(u.u64());
    s.count = u.u64();
    s.next_free_id = u.u64();
    s.id_checksum = u.u64();
    for (std::uint64_t nf = u.u64(), k = 0; k < nf; ++k) {
      DatasetHeader f;
      f.name = u.text();
      f.components = u.u64();
      f.checksum = u.u64();
      s.fields.push_back(std::move(f));
    }
    m.next_free_id[s.species] = s.next_free_id;
    d.global_count[s.species] = s.count;
    header.species.push_back(std::move(s));
  }
  return header;
}

std::string broadcast_string(MPI_Comm comm, std::string text) {
  std::uint64_t length = text.size();
  MPI_Bcast(&length, 1, MPI_UINT64_T, 0, comm);
  text.resize(static_cast<std::size_t>(length));
  // Chunks below 2^31 bytes (MPI counts are int).
  constexpr std::uint64_t kChunk = std::uint64_t{1} << 30;
  for (std::uint64_t at = 0; at < length; at += kChunk)
    MPI_Bcast(text.data() + at, static_cast<int>(std::min(kChunk, length - at)), MPI_CHAR, 0, comm);
  return text;
}

// Rank 0, serial: check the file is a tfsph checkpoint of a version we read and collect its
// metadata and dataset list.
FileHeader read_header(const std::string& path) {
  const h5::Context ctx("checkpoint '" + path + "'");
  std::error_code error;
  if (!fs::exists(path, error)) ctx.fail("file not found");
  if (fs::is_directory(path, error)) ctx.fail("is a directory, not a file");
  const std::string not_hdf5 = "truncated or not an HDF5 file";
  if (H5Fis_hdf5(path.c_str()) <= 0) ctx.fail(not_hdf5);
  h5::Handle access = h5::file_access(ctx, std::nullopt);
  h5::Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get()));
  if (file.get() < 0) ctx.fail(not_hdf5);
  const auto format = h5::read_string_attribute(ctx, file.get(), "format");
  if (!format || *format != kCheckpointFormat) fail("'" + path + "' is not a tfsph checkpoint");
  FileHeader header;
  CheckpointData& d = header.data;
  d.path = path;
  d.format_version = static_cast<int>(h5::read_int_attribute(ctx, file.get(), "format_version"));
  if (d.format_version != kCheckpointFormatVersion)
    ctx.fail("format version " + std::to_string(d.format_version) + "; this build reads version " +
             std::to_string(kCheckpointFormatVersion));
  CheckpointMeta& m = d.meta;
  m.step = h5::read_uint_attribute(ctx, file.get(), "step");
  m.time = h5::read_double_attribute(ctx, file.get(), "time");
  m.dt = h5::read_double_attribute(ctx, file.get(), "dt");
  m.next_frame = h5::read_int_attribute(ctx, file.get(), "next_frame");
  m.rng_seed = h5::read_uint_attribute(ctx, file.get(), "rng_seed");
  d.writer_ranks = static_cast<int>(h5::read_int_attribute(ctx, file.get(), "writer_ranks"));
  auto text_attribute = [&](const char* name) {
    auto value = h5::read_string_attribute(ctx, file.get(), name);
    if (!value) ctx.fail(std::string("string attribute '") + name + "' is missing");
    return *value;
  };
  m.physics_hash = text_attribute("physics_hash");
  d.code_version = text_attribute("code_version");

  if (!h5::has_child(file.get(), kMetaGroup)) ctx.fail("group 'meta' is missing");
  h5::Handle meta = ctx.own(H5Gopen2(file.get(), kMetaGroup, H5P_DEFAULT), "open group 'meta'");
  m.deck_yaml = h5::read_string_dataset(ctx, meta.get(), "deck");
  m.bubble_gas_constants = h5::read_double_array(ctx, meta.get(), "bubble_gas_constants");
  {
    h5::Handle scalars = ctx.own(H5Gopen2(meta.get(), "extra_scalars", H5P_DEFAULT), "open group 'meta/extra_scalars'");
    H5O_info_t info;
    ctx.check(H5Oget_info2(scalars.get(), &info, H5O_INFO_NUM_ATTRS), "H5Oget_info2");
    for (hsize_t i = 0; i < info.num_attrs; ++i) {
      const ssize_t length = H5Aget_name_by_idx(scalars.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
      if (length < 0) ctx.fail("reading meta/extra_scalars names failed");
      std::string name(static_cast<std::size_t>(length) + 1, '\0');
      H5Aget_name_by_idx(scalars.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
      name.resize(static_cast<std::size_t>(length));
      m.extra_scalars[name] = h5::read_double_attribute(ctx, scalars.get(), name);
    }
  }
  {
    h5::Handle arrays = ctx.own(H5Gopen2(meta.get(), "extra_arrays", H5P_DEFAULT), "open group 'meta/extra_arrays'");
    for (const auto& name : h5::child_names(ctx, arrays.get()))
      m.extra_arrays[name] = h5::read_double_array(ctx, arrays.get(), name);
  }

  for (const auto& group_name : h5::child_names(ctx, file.get())) {
    if (group_name == kMetaGroup) continue;
    const auto species = species_from_name(group_name);
    if (!species) ctx.fail("unexpected group '" + group_name + "' (species are film and bulk)");
    h5::Handle group = ctx.own(H5Gopen2(file.get(), group_name.c_str(), H5P_DEFAULT), "open group '" + group_name + "'");
    SpeciesHeader s;
    s.species = *species;
    s.count = h5::read_uint_attribute(ctx, group.get(), "count");
    s.next_free_id = h5::read_uint_attribute(ctx, group.get(), "next_free_id");
    bool has_ids = false;
    for (const auto& name : h5::child_names(ctx, group.get())) {
      const std::string where = group_name + "/" + name;
      h5::Handle dataset = ctx.own(H5Dopen2(group.get(), name.c_str(), H5P_DEFAULT), "open dataset '" + where + "'");
      const auto shape = h5::dataset_shape(ctx, dataset.get());
      const std::uint64_t checksum = h5::read_uint_attribute(ctx, dataset.get(), "checksum");
      if (name == kIdDataset) {
        if (shape.size() != 1 || shape[0] != s.count)
          ctx.fail("dataset '" + where + "' does not have shape (" + std::to_string(s.count) + ",)");
        s.id_checksum = checksum;
        has_ids = true;
        continue;
      }
      if (shape.size() != 2 || shape[0] != s.count || shape[1] == 0)
        ctx.fail("dataset '" + where + "' does not have shape (" + std::to_string(s.count) + ", components)");
      s.fields.push_back({name, shape[1], checksum});
    }
    if (!has_ids) ctx.fail("dataset '" + group_name + "/id' is missing");
    d.meta.next_free_id[s.species] = s.next_free_id;
    d.global_count[s.species] = s.count;
    header.species.push_back(std::move(s));
  }
  ctx.check(file.close(), "close");
  return header;
}

// Check the file's species and fields are exactly what the run declares; returns, for each
// requested species, its header.
std::vector<const SpeciesHeader*> match_species(const FileHeader& header, const std::vector<ParticleSet*>& species,
                                                const std::string& path) {
  const std::string prefix = "checkpoint '" + path + "': ";
  std::vector<const SpeciesHeader*> matched;
  for (const ParticleSet* set : species) {
    if (set == nullptr) fail("read_checkpoint: null species");
    auto found = std::find_if(header.species.begin(), header.species.end(),
                              [&](const SpeciesHeader& s) { return s.species == set->species(); });
    if (found == header.species.end())
      fail(prefix + "has no species '" + species_name(set->species()) + "'");
    if (std::find(matched.begin(), matched.end(), &*found) != matched.end())
      fail(std::string("read_checkpoint: species '") + species_name(set->species()) + "' passed twice");
    matched.push_back(&*found);
  }
  for (const auto& s : header.species)
    if (std::find(matched.begin(), matched.end(), &s) == matched.end())
      fail(prefix + "holds species '" + species_name(s.species) + "', which this run does not have");

  for (std::size_t k = 0; k < species.size(); ++k) {
    const FieldRegistry& registry = species[k]->fields();
    const SpeciesHeader& s = *matched[k];
    const std::string name = species_name(s.species);
    std::vector<std::string> only_in_file, only_declared, wrong_shape;
    for (const auto& f : s.fields) {
      const FieldId id = registry.find(f.name);
      if (id < 0 || !registry.spec(id).has(kCheckpointed)) {
        only_in_file.push_back(f.name);
      } else if (static_cast<std::uint64_t>(registry.spec(id).components) != f.components) {
        wrong_shape.push_back(f.name + " (" + std::to_string(f.components) + " components in the file, " +
                              std::to_string(registry.spec(id).components) + " declared)");
      }
    }
    for (FieldId id : registry.with(kCheckpointed)) {
      const std::string& field = registry.spec(id).name;
      if (std::none_of(s.fields.begin(), s.fields.end(), [&](const DatasetHeader& f) { return f.name == field; }))
        only_declared.push_back(field);
    }
    std::string problems;
    if (!only_in_file.empty()) problems += "; fields in the file but not declared as checkpointed: " + join(only_in_file);
    if (!only_declared.empty()) problems += "; checkpointed fields missing from the file: " + join(only_declared);
    if (!wrong_shape.empty()) problems += "; fields of a different shape: " + join(wrong_shape);
    if (!problems.empty()) fail(prefix + "species " + name + " does not match this build" + problems);
  }
  return matched;
}

void validate_for_write(const std::vector<const ParticleSet*>& species, const CheckpointMeta& meta, int keep) {
  if (keep < 1) fail("write_checkpoint: keep must be at least 1 (got " + std::to_string(keep) + ")");
  std::set<Species> seen;
  for (const ParticleSet* set : species) {
    if (set == nullptr) fail("write_checkpoint: null species");
    const std::string name = species_name(set->species());
    if (!seen.insert(set->species()).second) fail("write_checkpoint: species '" + name + "' passed twice");
    if (!meta.next_free_id.count(set->species()))
      fail("write_checkpoint: CheckpointMeta.next_free_id has no entry for species '" + name + "'");
    for (FieldId id : set->fields().with(kCheckpointed)) {
      const std::string& field = set->fields().spec(id).name;
      if (field == kIdDataset || !h5::valid_link_name(field))
        fail("write_checkpoint: field name '" + field + "' of species " + name + " cannot be stored");
    }
  }
  for (const auto& [name, value] : meta.extra_scalars)
    if (!h5::valid_link_name(name)) fail("write_checkpoint: bad extra scalar name '" + name + "'");
  for (const auto& [name, value] : meta.extra_arrays)
    if (!h5::valid_link_name(name)) fail("write_checkpoint: bad extra array name '" + name + "'");
}

struct SpeciesLayout {
  const ParticleSet* set = nullptr;
  std::vector<FieldId> fields;  // checkpointed
  std::uint64_t local = 0, offset = 0, total = 0, max_local = 0;
  std::uint64_t id_checksum = 0;
  std::vector<std::uint64_t> field_checksums;
};

// Rank 0, serial: the metadata, checksums and (last) the format tag.
void write_metadata(const h5::Context& ctx, const std::string& temporary, const std::vector<SpeciesLayout>& layouts,
                    const CheckpointMeta& meta, int writer_ranks) {
  h5::Handle access = h5::file_access(ctx, std::nullopt);
  h5::Handle file = ctx.own(H5Fopen(temporary.c_str(), H5F_ACC_RDWR, access.get()), "reopen for metadata");
  for (const auto& layout : layouts) {
    const char* name = species_name(layout.set->species());
    h5::Handle group = ctx.own(H5Gopen2(file.get(), name, H5P_DEFAULT), std::string("open group ") + name);
    h5::write_attribute(ctx, group.get(), "count", layout.total);
    h5::write_attribute(ctx, group.get(), "next_free_id", meta.next_free_id.at(layout.set->species()));
    {
      h5::Handle ids = ctx.own(H5Dopen2(group.get(), kIdDataset, H5P_DEFAULT), "open dataset id");
      h5::write_attribute(ctx, ids.get(), "checksum", layout.id_checksum);
    }
    for (std::size_t k = 0; k < layout.fields.size(); ++k) {
      const FieldSpec& spec = layout.set->fields().spec(layout.fields[k]);
      h5::Handle dataset = ctx.own(H5Dopen2(group.get(), spec.name.c_str(), H5P_DEFAULT), "open dataset " + spec.name);
      h5::write_attribute(ctx, dataset.get(), "checksum", layout.field_checksums[k]);
      h5::write_attribute(ctx, dataset.get(), "unit", spec.unit);
      h5::write_attribute(ctx, dataset.get(), "description", spec.description);
    }
  }
  h5::Handle group = ctx.own(H5Gcreate2(file.get(), kMetaGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group meta");
  h5::write_string_dataset(ctx, group.get(), "deck", meta.deck_yaml);
  h5::write_double_array(ctx, group.get(), "bubble_gas_constants", meta.bubble_gas_constants);
  {
    h5::Handle scalars = ctx.own(H5Gcreate2(group.get(), "extra_scalars", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                 "create group meta/extra_scalars");
    for (const auto& [name, value] : meta.extra_scalars) h5::write_attribute(ctx, scalars.get(), name, value);
  }
  {
    h5::Handle arrays = ctx.own(H5Gcreate2(group.get(), "extra_arrays", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                "create group meta/extra_arrays");
    for (const auto& [name, values] : meta.extra_arrays) h5::write_double_array(ctx, arrays.get(), name, values);
  }
  group.reset();
  const hid_t root = file.get();
  h5::write_attribute(ctx, root, "step", meta.step);
  h5::write_attribute(ctx, root, "time", meta.time);
  h5::write_attribute(ctx, root, "dt", meta.dt);
  h5::write_attribute(ctx, root, "next_frame", meta.next_frame);
  h5::write_attribute(ctx, root, "rng_seed", meta.rng_seed);
  h5::write_attribute(ctx, root, "physics_hash", meta.physics_hash);
  h5::write_attribute(ctx, root, "code_version", std::string(TFSPH_GIT_VERSION));
  h5::write_attribute(ctx, root, "writer_ranks", static_cast<std::int64_t>(writer_ranks));
  h5::write_attribute(ctx, root, "format_version", static_cast<std::int64_t>(kCheckpointFormatVersion));
  h5::write_attribute(ctx, root, "format", std::string(kCheckpointFormat));
  ctx.check(file.close(), "close after writing metadata");
}

// Rank 0: drop old checkpoints beyond `keep` (step <= current) and stale temporaries.
void prune(const std::string& directory, std::uint64_t current_step, int keep) {
  static const std::regex checkpoint_name(R"(checkpoint_(\d{9,})\.h5)");
  static const std::regex temporary_name(R"(checkpoint_\d{9,}\.h5\.tmp|latest\.tmp)");
  std::vector<std::pair<std::uint64_t, fs::path>> older;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    std::smatch match;
    if (std::regex_match(name, match, checkpoint_name)) {
      const std::uint64_t step = std::stoull(match[1].str());
      if (step <= current_step) older.emplace_back(step, entry.path());
    } else if (std::regex_match(name, temporary_name)) {
      fs::remove(entry.path(), error);
    }
  }
  std::sort(older.begin(), older.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = static_cast<std::size_t>(keep); k < older.size(); ++k) {
    if (!fs::remove(older[k].second, error) && error)
      Log::rank_error("warning: cannot delete old checkpoint '" + older[k].second.string() + "': " + error.message());
  }
}

void write_checkpoint_file(MPI_Comm comm, const h5::Context& ctx, const std::string& temporary,
                           std::vector<SpeciesLayout>& layouts, const CheckpointMeta& meta) {
  const int rank = comm_rank(comm), size = comm_size(comm);
  {
    h5::Handle file;
    h5::Handle transfer;
    run_collective(comm, [&] {
      h5::Handle access = h5::file_access(ctx, comm);
      transfer = h5::collective_transfer(ctx);
      file = ctx.own(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), "create");
    });
    for (auto& layout : layouts) {
      const char* name = species_name(layout.set->species());
      h5::Handle group;
      run_collective(comm, [&] {
        group = ctx.own(H5Gcreate2(file.get(), name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), std::string("create group ") + name);
      });
      h5::write_dataset_collective(comm, ctx, group.get(), kIdDataset, H5T_STD_U64LE, H5T_NATIVE_UINT64,
                                   sizeof(std::uint64_t), layout.set->ids().data(), layout.offset, layout.local,
                                   layout.total, layout.max_local, 0, transfer.get());
      for (FieldId f : layout.fields) {
        const FieldSpec& spec = layout.set->fields().spec(f);
        h5::write_dataset_collective(comm, ctx, group.get(), spec.name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                                     sizeof(double), layout.set->data(f), layout.offset, layout.local, layout.total,
                                     layout.max_local, spec.components, transfer.get());
      }
      const herr_t closed = group.close();
      check_collective(comm, closed < 0 ? ctx.prefix() + ": closing group failed" : "");
    }
    transfer.reset();
    const herr_t closed = file.close();
    check_collective(comm, closed < 0 ? ctx.prefix() + ": closing the file failed (disk full?)" : "");
  }
  run_collective(comm, [&] {
    if (rank == 0) write_metadata(ctx, temporary, layouts, meta, size);
  });
}

}  // namespace

std::string checkpoint_file_name(std::uint64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "checkpoint_%09llu.h5", static_cast<unsigned long long>(step));
  return name;
}

std::uint64_t checkpoint_checksum(const std::uint64_t* ids, const double* values, std::size_t count, int components) {
  std::uint64_t sum = 0;
  const std::size_t c = static_cast<std::size_t>(components);
  for (std::size_t i = 0; i < count; ++i) {
    // Key per (particle, component), so swapped rows or components change the sum.
    const std::uint64_t particle_key = mix64(ids[i] ^ 0x2545f4914f6cdd1dULL);
    for (std::size_t k = 0; k < c; ++k)
      sum += mix64(mix64(particle_key + 0x9e3779b97f4a7c15ULL * (k + 1)) ^ double_bits(values[i * c + k]));
  }
  return sum;
}

std::uint64_t checkpoint_id_checksum(const std::uint64_t* ids, std::size_t count) {
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < count; ++i) sum += mix64(ids[i] + 0x632be59bd9b4e019ULL);
  return sum;
}

void write_checkpoint(MPI_Comm comm, const std::string& directory, const std::vector<const ParticleSet*>& species,
                      const CheckpointMeta& meta, int keep) {
  ScopedEvent event("CheckpointWrite");
  h5::silence_errors();
  const int rank = comm_rank(comm);
  const std::string file_name = checkpoint_file_name(meta.step);
  const std::string final_path = (fs::path(directory) / file_name).string();
  const h5::Context ctx("checkpoint '" + final_path + "'");

  run_collective(comm, [&] { validate_for_write(species, meta, keep); });

  // Offsets of each rank's slab, totals and checksums: three collectives for all species.
  const std::size_t n_species = species.size();
  std::vector<SpeciesLayout> layouts(n_species);
  std::vector<std::uint64_t> local(n_species), offset(n_species, 0), total(n_species), max_local(n_species);
  std::vector<std::uint64_t> checksums;
  for (std::size_t s = 0; s < n_species; ++s) {
    SpeciesLayout& layout = layouts[s];
    layout.set = species[s];
    layout.fields = layout.set->fields().with(kCheckpointed);
    local[s] = layout.set->n_owned();
    const std::uint64_t* ids = layout.set->ids().data();
    checksums.push_back(checkpoint_id_checksum(ids, local[s]));
    for (FieldId f : layout.fields)
      checksums.push_back(checkpoint_checksum(ids, layout.set->data(f), local[s], layout.set->fields().spec(f).components));
  }
  if (n_species > 0) {
    const int n = static_cast<int>(n_species);
    MPI_Exscan(local.data(), offset.data(), n, MPI_UINT64_T, MPI_SUM, comm);
    if (rank == 0) std::fill(offset.begin(), offset.end(), 0);  // MPI_Exscan leaves rank 0 undefined
    MPI_Allreduce(local.data(), total.data(), n, MPI_UINT64_T, MPI_SUM, comm);
    MPI_Allreduce(local.data(), max_local.data(), n, MPI_UINT64_T, MPI_MAX, comm);
    // Unsigned sums wrap mod 2^64, as the checksum is defined.
    MPI_Allreduce(MPI_IN_PLACE, checksums.data(), static_cast<int>(checksums.size()), MPI_UINT64_T, MPI_SUM, comm);
  }
  std::size_t next_checksum = 0;
  for (std::size_t s = 0; s < n_species; ++s) {
    SpeciesLayout& layout = layouts[s];
    layout.local = local[s];
    layout.offset = offset[s];
    layout.total = total[s];
    layout.max_local = max_local[s];
    layout.id_checksum = checksums[next_checksum++];
    for (std::size_t k = 0; k < layout.fields.size(); ++k) layout.field_checksums.push_back(checksums[next_checksum++]);
  }

  run_collective(comm, [&] {
    if (rank != 0) return;
    std::error_code error;
    fs::create_directories(directory, error);
    if (error) ctx.fail("cannot create directory '" + directory + "': " + error.message());
  });

  h5::publish_through_temporary(comm, ctx, final_path, true, [&](const std::string& temporary) {
    write_checkpoint_file(comm, ctx, temporary, layouts, meta);
  });
  // The new checkpoint is complete; now move the pointer and prune.
  run_collective(comm, [&] {
    if (rank != 0) return;
    h5::replace_file_atomically((fs::path(directory) / "latest").string(), file_name + "\n", true);
    prune(directory, meta.step, keep);
  });
}

std::string resolve_checkpoint_path(const std::string& arg, const std::string& directory) {
  if (arg != "latest") return arg;
  const std::string pointer = (fs::path(directory) / "latest").string();
  std::ifstream in(pointer);
  if (!in) fail("no checkpoint to restart from: '" + pointer + "' does not exist");
  std::string name;
  std::getline(in, name);
  while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
  if (name.empty() || !h5::valid_link_name(name)) fail("checkpoint pointer '" + pointer + "' is empty or malformed");
  return (fs::path(directory) / name).string();
}

CheckpointData read_checkpoint(MPI_Comm comm, const std::string& path, const std::vector<ParticleSet*>& species) {
  ScopedEvent event("CheckpointRead");
  h5::silence_errors();
  const int rank = comm_rank(comm), size = comm_size(comm);
  const h5::Context ctx("checkpoint '" + path + "'");

  std::string packed;
  run_collective(comm, [&] {
    if (rank == 0) packed = pack(read_header(path));
  });
  FileHeader header = unpack(broadcast_string(comm, packed), path);
  std::vector<const SpeciesHeader*> matched;
  run_collective(comm, [&] { matched = match_species(header, species, path); });

  std::vector<std::uint64_t> checksums;
  std::vector<std::string> checksum_names;
  {
    h5::Handle file;
    h5::Handle transfer;
    run_collective(comm, [&] {
      h5::Handle access = h5::file_access(ctx, comm);
      transfer = h5::collective_transfer(ctx);
      file = ctx.own(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get()), "open");
    });
    for (std::size_t k = 0; k < species.size(); ++k) {
      ParticleSet& set = *species[k];
      const SpeciesHeader& s = *matched[k];
      const std::string name = species_name(s.species);
      const auto [first_row, rows] = even_slab(s.count, rank, size);
      run_collective(comm, [&] { set.resize_owned(static_cast<std::size_t>(rows)); });  // may run out of memory
      const std::uint64_t max_rows = even_slab(s.count, 0, size).second;
      h5::Handle group;
      run_collective(comm, [&] { group = ctx.own(H5Gopen2(file.get(), name.c_str(), H5P_DEFAULT), "open group " + name); });

      auto read_dataset = [&](const std::string& dataset_name, hid_t mem_type, std::size_t element_bytes, void* buffer,
                              int components) {
        h5::Handle dataset;
        run_collective(comm, [&] {
          dataset = ctx.own(H5Dopen2(group.get(), dataset_name.c_str(), H5P_DEFAULT),
                            "open dataset " + name + "/" + dataset_name);
        });
        if (s.count > 0) {
          const int pieces = h5::transfer_pieces(max_rows, element_bytes * static_cast<std::size_t>(std::max(components, 1)));
          run_collective(comm, [&] {
            h5::read_rows(ctx, dataset.get(), mem_type, element_bytes, buffer, first_row, rows, components, pieces,
                          transfer.get());
          });
        }
        dataset.reset();
      };

      std::uint64_t* ids = set.ids().data();
      read_dataset(kIdDataset, H5T_NATIVE_UINT64, sizeof(std::uint64_t), ids, 0);
      checksums.push_back(checkpoint_id_checksum(ids, rows));
      checksum_names.push_back(name + "/id");
      for (const auto& field : s.fields) {
        const FieldId f = set.fields().require(field.name);
        const int components = set.fields().spec(f).components;
        read_dataset(field.name, H5T_NATIVE_DOUBLE, sizeof(double), set.data(f), components);
        checksums.push_back(checkpoint_checksum(ids, set.data(f), rows, components));
        checksum_names.push_back(name + "/" + field.name);
      }
    }
    transfer.reset();
    const herr_t closed = file.close();
    check_collective(comm, closed < 0 ? ctx.prefix() + ": closing failed" : "");
  }

  if (!checksums.empty())
    MPI_Allreduce(MPI_IN_PLACE, checksums.data(), static_cast<int>(checksums.size()), MPI_UINT64_T, MPI_SUM, comm);
  std::size_t next = 0;
  for (const SpeciesHeader* s : matched) {
    // Same data on every rank after the reduction, so every rank throws the same error.
    if (checksums[next] != s->id_checksum)
      ctx.fail("dataset " + checksum_names[next] + " fails its checksum (file corrupted)");
    ++next;
    for (const auto& field : s->fields) {
      if (checksums[next] != field.checksum)
        ctx.fail("dataset " + checksum_names[next] + " fails its checksum (file corrupted)");
      ++next;
    }
  }
  return header.data;
}

}  // namespace tfsph
