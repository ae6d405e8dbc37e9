#pragma once
// Small helpers shared by checkpoint and frame output: owned HDF5 handles, return-code checks
// that become tfsph::Error messages naming the file, attributes, row-slab I/O and atomic file
// replacement. Internal to io/.
#include <hdf5.h>
#include <mpi.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tfsph::h5 {

// Turn off HDF5's own error printing; callers report failures as tfsph::Error.
void silence_errors();

// Owns an HDF5 identifier of any kind and closes it with the matching H5?close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  // Close now, returning HDF5's status (negative on failure, e.g. a failed final flush).
  herr_t close();
  void reset() { (void)close(); }

 private:
  hid_t id_ = -1;
};

// Error messages look like "<context>: <what> failed (HDF5: <innermost HDF5 message>)".
class Context {
 public:
  explicit Context(std::string prefix) : prefix_(std::move(prefix)) {}
  const std::string& prefix() const { return prefix_; }
  [[noreturn]] void fail(const std::string& what) const;
  // Throw unless id >= 0 (an HDF5 identifier) / status >= 0 (an herr_t).
  hid_t check_id(hid_t id, const std::string& what) const;
  void check(herr_t status, const std::string& what) const;
  Handle own(hid_t id, const std::string& what) const { return Handle(check_id(id, what)); }

 private:
  std::string prefix_;
};

// File access: MPI-IO on `comm` with collective metadata, or the serial driver (comm absent).
Handle file_access(const Context& ctx, std::optional<MPI_Comm> comm);
// Collective data transfer.
Handle collective_transfer(const Context& ctx);

// New contiguous dataset of `rows` x `components` (a 1-D dataset when components == 0) of the
// given file type. No fill values are written: every element is written by the caller.
Handle create_dataset(const Context& ctx, hid_t parent, const std::string& name, hid_t file_type,
                      std::uint64_t rows, int components);

// How many collective calls a slab transfer is split into so no rank moves more than 1 GiB in
// one call (MPI-IO counts are int). Same on every rank given the global maximum of local rows.
int transfer_pieces(std::uint64_t max_local_rows, std::size_t row_bytes);

// Collective over the file's communicator: this rank moves rows [first_row, first_row + rows)
// of a (N, components) or (N,) dataset from/to `buffer` (rows x max(components,1) elements of
// mem_type), in `pieces` collective calls (every rank passes the same `pieces`).
void write_rows(const Context& ctx, hid_t dataset, hid_t mem_type, std::size_t element_bytes,
                const void* buffer, std::uint64_t first_row, std::uint64_t rows, int components,
                int pieces, hid_t transfer);
void read_rows(const Context& ctx, hid_t dataset, hid_t mem_type, std::size_t element_bytes,
               void* buffer, std::uint64_t first_row, std::uint64_t rows, int components,
               int pieces, hid_t transfer);

// Collective over the file's communicator: create dataset `name` of total_rows x components
// (1-D when components == 0) and write this rank's rows [first_row, first_row + local_rows)
// from `buffer`. Agreement points (check_collective) sit between creation, the collective
// write and the close, so no rank waits in a write that another rank skipped after a failure.
void write_dataset_collective(MPI_Comm comm, const Context& ctx, hid_t parent, const std::string& name,
                              hid_t file_type, hid_t mem_type, std::size_t element_bytes, const void* buffer,
                              std::uint64_t first_row, std::uint64_t local_rows, std::uint64_t total_rows,
                              std::uint64_t max_local_rows, int components, hid_t transfer);

// Shape of a dataset (empty for a scalar dataset).
std::vector<std::uint64_t> dataset_shape(const Context& ctx, hid_t dataset);

// Attributes (serial use). Strings are written variable-length UTF-8; readers accept fixed-length too.
void write_attribute(const Context& ctx, hid_t object, const std::string& name, double value);
void write_attribute(const Context& ctx, hid_t object, const std::string& name, std::int64_t value);
void write_attribute(const Context& ctx, hid_t object, const std::string& name, std::uint64_t value);
void write_attribute(const Context& ctx, hid_t object, const std::string& name, const std::string& value);
bool has_attribute(hid_t object, const std::string& name);
double read_double_attribute(const Context& ctx, hid_t object, const std::string& name);
std::int64_t read_int_attribute(const Context& ctx, hid_t object, const std::string& name);
std::uint64_t read_uint_attribute(const Context& ctx, hid_t object, const std::string& name);
// nullopt when the attribute is absent or not a string.
std::optional<std::string> read_string_attribute(const Context& ctx, hid_t object, const std::string& name);

// Whole small datasets (serial use).
void write_string_dataset(const Context& ctx, hid_t parent, const std::string& name, const std::string& text);
std::string read_string_dataset(const Context& ctx, hid_t parent, const std::string& name);
void write_double_array(const Context& ctx, hid_t parent, const std::string& name, const std::vector<double>& values);
std::vector<double> read_double_array(const Context& ctx, hid_t parent, const std::string& name);

// Names of the links directly under a group, in HDF5's name order.
std::vector<std::string> child_names(const Context& ctx, hid_t group);
bool has_child(hid_t group, const std::string& name);

// A name usable as one HDF5 link or attribute name: non-empty, no '/', not ".".
bool valid_link_name(const std::string& name);

// Durability for atomic replacement: fsync a file or a directory; throw Error on failure.
void fsync_path(const std::string& path, bool is_directory);
// Write `text` to `path`.tmp, fsync, rename over `path`, fsync the directory.
void replace_file_atomically(const std::string& path, const std::string& text, bool durable);

// Collective: `write(temporary)` makes the whole file at `path`.tmp (every rank takes part); then
// rank 0 fsyncs it (when `durable`), renames it over `path` and fsyncs the directory. On any
// failure rank 0 removes the temporary and the Error propagates, so `path` is either the old file
// or the complete new one, never a partial one.
void publish_through_temporary(MPI_Comm comm, const Context& ctx, const std::string& path, bool durable,
                               const std::function<void(const std::string& temporary)>& write);

// Shortest text that reads back to the same double (std::to_chars).
std::string shortest(double value);

}  // namespace tfsph::h5
