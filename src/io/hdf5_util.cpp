#include "io/hdf5_util.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/error.hpp"

namespace tfsph::h5 {

namespace {

constexpr std::uint64_t kMaxBytesPerCall = std::uint64_t{1} << 30;

// The innermost (most specific) message on HDF5's error stack, e.g. "truncated file: eof = ...".
herr_t innermost_error(unsigned n, const H5E_error2_t* error, void* client) {
  auto* text = static_cast<std::string*>(client);
  if (n == 0 && error != nullptr && error->desc != nullptr) *text = error->desc;
  return 0;
}

std::string hdf5_detail() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost_error, &text);
  return text;
}

// Variable-length UTF-8: h5py shows these as str (fixed-length strings come back as bytes).
Handle string_type(const Context& ctx) {
  Handle type = ctx.own(H5Tcopy(H5T_C_S1), "H5Tcopy");
  ctx.check(H5Tset_size(type.get(), H5T_VARIABLE), "H5Tset_size");
  ctx.check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "H5Tset_cset");
  return type;
}

// Read a string from an attribute (is_attribute) or a dataset, fixed or variable length.
std::optional<std::string> read_string(const Context& ctx, hid_t object, bool is_attribute) {
  Handle type = ctx.own(is_attribute ? H5Aget_type(object) : H5Dget_type(object), "get string type");
  if (H5Tget_class(type.get()) != H5T_STRING) return std::nullopt;
  const htri_t variable = H5Tis_variable_str(type.get());
  ctx.check(variable, "H5Tis_variable_str");
  Handle memory_type = ctx.own(H5Tcopy(H5T_C_S1), "H5Tcopy");
  ctx.check(H5Tset_cset(memory_type.get(), H5Tget_cset(type.get())), "H5Tset_cset");
  if (variable > 0) {
    ctx.check(H5Tset_size(memory_type.get(), H5T_VARIABLE), "H5Tset_size");
    char* text = nullptr;
    ctx.check(is_attribute ? H5Aread(object, memory_type.get(), &text)
                           : H5Dread(object, memory_type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &text),
              "read string");
    std::string result = text != nullptr ? std::string(text) : std::string();
    H5free_memory(text);
    return result;
  }
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0) ctx.fail("H5Tget_size");
  ctx.check(H5Tset_size(memory_type.get(), size), "H5Tset_size");
  ctx.check(H5Tset_strpad(memory_type.get(), H5T_STR_NULLPAD), "H5Tset_strpad");
  std::string buffer(size, '\0');
  ctx.check(is_attribute ? H5Aread(object, memory_type.get(), buffer.data())
                         : H5Dread(object, memory_type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
            "read string");
  buffer.resize(strnlen(buffer.data(), size));
  return buffer;
}

template <class T>
void write_scalar_attribute(const Context& ctx, hid_t object, const std::string& name, hid_t type, T value) {
  Handle space = ctx.own(H5Screate(H5S_SCALAR), "H5Screate");
  Handle attribute = ctx.own(H5Acreate2(object, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                             "create attribute '" + name + "'");
  ctx.check(H5Awrite(attribute.get(), type, &value), "write attribute '" + name + "'");
}

template <class T>
T read_scalar_attribute(const Context& ctx, hid_t object, const std::string& name, hid_t type) {
  if (!has_attribute(object, name)) ctx.fail("attribute '" + name + "' is missing");
  Handle attribute = ctx.own(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open attribute '" + name + "'");
  Handle space = ctx.own(H5Aget_space(attribute.get()), "H5Aget_space");
  if (H5Sget_simple_extent_npoints(space.get()) != 1) ctx.fail("attribute '" + name + "' is not a single value");
  Handle file_type = ctx.own(H5Aget_type(attribute.get()), "H5Aget_type");
  const H5T_class_t type_class = H5Tget_class(file_type.get());
  if (type_class != H5T_INTEGER && type_class != H5T_FLOAT) ctx.fail("attribute '" + name + "' is not a number");
  T value{};
  ctx.check(H5Aread(attribute.get(), type, &value), "read attribute '" + name + "'");
  return value;
}

void transfer_rows(const Context& ctx, bool write, hid_t dataset, hid_t mem_type, std::size_t element_bytes,
                   const void* buffer, std::uint64_t first_row, std::uint64_t rows, int components, int pieces,
                   hid_t transfer) {
  const int rank = components == 0 ? 1 : 2;
  const std::uint64_t per_row = static_cast<std::uint64_t>(std::max(components, 1));
  std::string first_error;
  // Every rank must make the same number of collective calls even after a local failure, or
  // the others would wait forever; so failures are remembered and thrown after the loop.
  Handle file_space(H5Dget_space(dataset));
  if (file_space.get() < 0) first_error = "H5Dget_space";
  static const double dummy = 0.0;
  for (int p = 0; p < pieces; ++p) {
    const std::uint64_t up = static_cast<std::uint64_t>(p), np = static_cast<std::uint64_t>(pieces);
    const std::uint64_t begin = (rows / np) * up + std::min(up, rows % np);
    const std::uint64_t end = (rows / np) * (up + 1) + std::min(up + 1, rows % np);
    const hsize_t count[2] = {static_cast<hsize_t>(end - begin), static_cast<hsize_t>(per_row)};
    Handle memory_space;
    if (count[0] == 0) {
      const hsize_t one = 1;
      memory_space = Handle(H5Screate_simple(1, &one, nullptr));
      if (memory_space.get() >= 0) H5Sselect_none(memory_space.get());
      if (file_space.get() >= 0) H5Sselect_none(file_space.get());
    } else {
      const hsize_t start[2] = {static_cast<hsize_t>(first_row + begin), 0};
      memory_space = Handle(H5Screate_simple(rank, count, nullptr));
      if (file_space.get() >= 0 &&
          H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 &&
          first_error.empty())
        first_error = "H5Sselect_hyperslab";
    }
    if (memory_space.get() < 0 && first_error.empty()) first_error = "H5Screate_simple";
    const char* bytes = count[0] == 0 ? reinterpret_cast<const char*>(&dummy)
                                      : static_cast<const char*>(buffer) + begin * per_row * element_bytes;
    herr_t status = write ? H5Dwrite(dataset, mem_type, memory_space.get(), file_space.get(), transfer, bytes)
                          : H5Dread(dataset, mem_type, memory_space.get(), file_space.get(), transfer,
                                    const_cast<char*>(bytes));
    if (status < 0 && first_error.empty()) first_error = (write ? "H5Dwrite" : "H5Dread") + (" (HDF5: " + hdf5_detail() + ")");
  }
  if (!first_error.empty()) ctx.fail(first_error);
}

}  // namespace

void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.id_;
    other.id_ = -1;
  }
  return *this;
}

herr_t Handle::close() {
  if (id_ < 0) return 0;
  const hid_t id = id_;
  id_ = -1;
  switch (H5Iget_type(id)) {
    case H5I_FILE: return H5Fclose(id);
    case H5I_GROUP: return H5Gclose(id);
    case H5I_DATASET: return H5Dclose(id);
    case H5I_DATASPACE: return H5Sclose(id);
    case H5I_DATATYPE: return H5Tclose(id);
    case H5I_ATTR: return H5Aclose(id);
    case H5I_GENPROP_LST: return H5Pclose(id);
    default: return -1;
  }
}

void Context::fail(const std::string& what) const { tfsph::fail(prefix_ + ": " + what); }

hid_t Context::check_id(hid_t id, const std::string& what) const {
  if (id < 0) {
    const std::string detail = hdf5_detail();
    fail(what + " failed" + (detail.empty() ? "" : " (HDF5: " + detail + ")"));
  }
  return id;
}

void Context::check(herr_t status, const std::string& what) const {
  if (status < 0) {
    const std::string detail = hdf5_detail();
    fail(what + " failed" + (detail.empty() ? "" : " (HDF5: " + detail + ")"));
  }
}

Handle file_access(const Context& ctx, std::optional<MPI_Comm> comm) {
  Handle access = ctx.own(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate(file access)");
  // Lock where the file system supports it, but do not fail where it does not (e.g. some
  // parallel file systems without flock).
  ctx.check(H5Pset_file_locking(access.get(), true, true), "H5Pset_file_locking");
  if (comm) {
    ctx.check(H5Pset_fapl_mpio(access.get(), *comm, MPI_INFO_NULL), "H5Pset_fapl_mpio");
    // Collective metadata: rank 0 reads and broadcasts, so all ranks see the same metadata
    // and a metadata failure is seen by all.
    ctx.check(H5Pset_all_coll_metadata_ops(access.get(), true), "H5Pset_all_coll_metadata_ops");
    ctx.check(H5Pset_coll_metadata_write(access.get(), true), "H5Pset_coll_metadata_write");
  }
  return access;
}

Handle collective_transfer(const Context& ctx) {
  Handle transfer = ctx.own(H5Pcreate(H5P_DATASET_XFER), "H5Pcreate(transfer)");
  ctx.check(H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE), "H5Pset_dxpl_mpio");
  return transfer;
}

Handle create_dataset(const Context& ctx, hid_t parent, const std::string& name, hid_t file_type,
                      std::uint64_t rows, int components) {
  const hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(std::max(components, 1))};
  Handle space = ctx.own(H5Screate_simple(components == 0 ? 1 : 2, dims, nullptr), "H5Screate_simple");
  Handle create = ctx.own(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate(dataset create)");
  ctx.check(H5Pset_fill_time(create.get(), H5D_FILL_TIME_NEVER), "H5Pset_fill_time");
  return ctx.own(H5Dcreate2(parent, name.c_str(), file_type, space.get(), H5P_DEFAULT, create.get(), H5P_DEFAULT),
                 "create dataset '" + name + "'");
}

int transfer_pieces(std::uint64_t max_local_rows, std::size_t row_bytes) {
  const std::uint64_t bytes = max_local_rows * std::max<std::uint64_t>(row_bytes, 1);
  return static_cast<int>(std::max<std::uint64_t>(1, (bytes + kMaxBytesPerCall - 1) / kMaxBytesPerCall));
}

void write_rows(const Context& ctx, hid_t dataset, hid_t mem_type, std::size_t element_bytes, const void* buffer,
                std::uint64_t first_row, std::uint64_t rows, int components, int pieces, hid_t transfer) {
  transfer_rows(ctx, true, dataset, mem_type, element_bytes, buffer, first_row, rows, components, pieces, transfer);
}

void read_rows(const Context& ctx, hid_t dataset, hid_t mem_type, std::size_t element_bytes, void* buffer,
               std::uint64_t first_row, std::uint64_t rows, int components, int pieces, hid_t transfer) {
  transfer_rows(ctx, false, dataset, mem_type, element_bytes, buffer, first_row, rows, components, pieces, transfer);
}

void write_dataset_collective(MPI_Comm comm, const Context& ctx, hid_t parent, const std::string& name,
                              hid_t file_type, hid_t mem_type, std::size_t element_bytes, const void* buffer,
                              std::uint64_t first_row, std::uint64_t local_rows, std::uint64_t total_rows,
                              std::uint64_t max_local_rows, int components, hid_t transfer) {
  Handle dataset;
  run_collective(comm, [&] { dataset = create_dataset(ctx, parent, name, file_type, total_rows, components); });
  if (total_rows > 0) {
    const std::size_t row_bytes = element_bytes * static_cast<std::size_t>(std::max(components, 1));
    const int pieces = transfer_pieces(max_local_rows, row_bytes);
    run_collective(comm, [&] {
      write_rows(ctx, dataset.get(), mem_type, element_bytes, buffer, first_row, local_rows, components, pieces,
                 transfer);
    });
  }
  const herr_t closed = dataset.close();
  check_collective(comm, closed < 0 ? ctx.prefix() + ": closing dataset '" + name + "' failed" : "");
}

std::vector<std::uint64_t> dataset_shape(const Context& ctx, hid_t dataset) {
  Handle space = ctx.own(H5Dget_space(dataset), "H5Dget_space");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) ctx.fail("H5Sget_simple_extent_ndims failed");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) ctx.check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), "H5Sget_simple_extent_dims");
  return {dims.begin(), dims.end()};
}

void write_attribute(const Context& ctx, hid_t object, const std::string& name, double value) {
  write_scalar_attribute(ctx, object, name, H5T_NATIVE_DOUBLE, value);
}
void write_attribute(const Context& ctx, hid_t object, const std::string& name, std::int64_t value) {
  write_scalar_attribute(ctx, object, name, H5T_NATIVE_INT64, value);
}
void write_attribute(const Context& ctx, hid_t object, const std::string& name, std::uint64_t value) {
  write_scalar_attribute(ctx, object, name, H5T_NATIVE_UINT64, value);
}

void write_attribute(const Context& ctx, hid_t object, const std::string& name, const std::string& value) {
  Handle type = string_type(ctx);
  Handle space = ctx.own(H5Screate(H5S_SCALAR), "H5Screate");
  Handle attribute = ctx.own(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                             "create attribute '" + name + "'");
  const char* text = value.c_str();
  ctx.check(H5Awrite(attribute.get(), type.get(), &text), "write attribute '" + name + "'");
}

bool has_attribute(hid_t object, const std::string& name) { return H5Aexists(object, name.c_str()) > 0; }

double read_double_attribute(const Context& ctx, hid_t object, const std::string& name) {
  return read_scalar_attribute<double>(ctx, object, name, H5T_NATIVE_DOUBLE);
}
std::int64_t read_int_attribute(const Context& ctx, hid_t object, const std::string& name) {
  return read_scalar_attribute<std::int64_t>(ctx, object, name, H5T_NATIVE_INT64);
}
std::uint64_t read_uint_attribute(const Context& ctx, hid_t object, const std::string& name) {
  return read_scalar_attribute<std::uint64_t>(ctx, object, name, H5T_NATIVE_UINT64);
}

std::optional<std::string> read_string_attribute(const Context& ctx, hid_t object, const std::string& name) {
  if (!has_attribute(object, name)) return std::nullopt;
  Handle attribute = ctx.own(H5Aopen(object, name.c_str(), H5P_DEFAULT), "open attribute '" + name + "'");
  return read_string(ctx, attribute.get(), true);
}

void write_string_dataset(const Context& ctx, hid_t parent, const std::string& name, const std::string& text) {
  Handle type = string_type(ctx);
  Handle space = ctx.own(H5Screate(H5S_SCALAR), "H5Screate");
  Handle dataset = ctx.own(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                      H5P_DEFAULT),
                           "create dataset '" + name + "'");
  const char* data = text.c_str();
  ctx.check(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &data), "write dataset '" + name + "'");
}

std::string read_string_dataset(const Context& ctx, hid_t parent, const std::string& name) {
  if (!has_child(parent, name)) ctx.fail("dataset '" + name + "' is missing");
  Handle dataset = ctx.own(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset '" + name + "'");
  auto text = read_string(ctx, dataset.get(), false);
  if (!text) ctx.fail("dataset '" + name + "' is not a string");
  return *text;
}

void write_double_array(const Context& ctx, hid_t parent, const std::string& name, const std::vector<double>& values) {
  Handle dataset = create_dataset(ctx, parent, name, H5T_IEEE_F64LE, values.size(), 0);
  if (values.empty()) return;
  ctx.check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
            "write dataset '" + name + "'");
}

std::vector<double> read_double_array(const Context& ctx, hid_t parent, const std::string& name) {
  if (!has_child(parent, name)) ctx.fail("dataset '" + name + "' is missing");
  Handle dataset = ctx.own(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), "open dataset '" + name + "'");
  const auto shape = dataset_shape(ctx, dataset.get());
  if (shape.size() != 1) ctx.fail("dataset '" + name + "' is not a 1-D array");
  std::vector<double> values(shape[0]);
  if (!values.empty())
    ctx.check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              "read dataset '" + name + "'");
  return values;
}

namespace {
herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* client) {
  static_cast<std::vector<std::string>*>(client)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> child_names(const Context& ctx, hid_t group) {
  std::vector<std::string> names;
  ctx.check(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names), "H5Literate");
  return names;
}

bool has_child(hid_t group, const std::string& name) {
  return valid_link_name(name) && H5Lexists(group, name.c_str(), H5P_DEFAULT) > 0;
}

bool valid_link_name(const std::string& name) {
  return !name.empty() && name != "." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

void fsync_path(const std::string& path, bool is_directory) {
  const int fd = ::open(path.c_str(), O_RDONLY | (is_directory ? O_DIRECTORY : 0));
  if (fd < 0) tfsph::fail("cannot open '" + path + "' to sync it: " + std::strerror(errno));
  const int status = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  // Some file systems refuse fsync on directories (EINVAL); the rename is still atomic there.
  if (status != 0 && !(is_directory && saved == EINVAL))
    tfsph::fail("fsync of '" + path + "' failed: " + std::strerror(saved));
}

void replace_file_atomically(const std::string& path, const std::string& text, bool durable) {
  const std::string temporary = path + ".tmp";
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) tfsph::fail("cannot create '" + temporary + "': " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size() && std::fflush(file) == 0 &&
                       (!durable || ::fsync(fileno(file)) == 0);
  const int saved = errno;
  if (std::fclose(file) != 0 || !written)
    tfsph::fail("cannot write '" + temporary + "': " + std::strerror(written ? errno : saved));
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) tfsph::fail("cannot rename '" + temporary + "' to '" + path + "': " + error.message());
  if (durable) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    fsync_path(parent.empty() ? std::string(".") : parent.string(), true);
  }
}

void publish_through_temporary(MPI_Comm comm, const Context& ctx, const std::string& path, bool durable,
                               const std::function<void(const std::string& temporary)>& write) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::string temporary = path + ".tmp";
  try {
    write(temporary);
    run_collective(comm, [&] {
      if (rank != 0) return;
      if (durable) fsync_path(temporary, false);
      std::error_code error;
      std::filesystem::rename(temporary, path, error);
      if (error) ctx.fail("cannot rename '" + temporary + "': " + error.message());
      if (durable) {
        const std::filesystem::path parent = std::filesystem::path(path).parent_path();
        fsync_path(parent.empty() ? std::string(".") : parent.string(), true);
      }
    });
  } catch (const Error&) {
    if (rank == 0) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
    }
    throw;
  }
}

std::string shortest(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace tfsph::h5
