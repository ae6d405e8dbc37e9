#include "io/diagnostics_csv.hpp"

#include <charconv>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "core/error.hpp"
#include "io/hdf5_util.hpp"

namespace tfsph {

namespace fs = std::filesystem;

namespace {

void check_column_names(const std::vector<std::string>& columns) {
  std::set<std::string> seen = {"step", "time_s"};
  for (const auto& name : columns) {
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos)
      fail("diagnostics: column name '" + name + "' is empty or contains a comma, quote or line break");
    if (!seen.insert(name).second) fail("diagnostics: column '" + name + "' is reserved or given twice");
  }
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot read '" + path + "'");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Bytes of `text` to keep on a restart at `restart_step`: the header and every complete row
// with step <= restart_step, up to the first row beyond it. npos: the header is incomplete.
std::size_t bytes_to_keep(const std::string& text, const std::string& expected_header, std::uint64_t restart_step,
                          const std::string& path) {
  const std::size_t header_end = text.find('\n');
  if (header_end == std::string::npos) return std::string::npos;
  std::string header = text.substr(0, header_end);
  if (!header.empty() && header.back() == '\r') header.pop_back();
  if (header != expected_header)
    fail("diagnostics file '" + path + "' has columns\n  " + header + "\nbut this run writes\n  " + expected_header +
         "\nmove it away to restart");
  std::size_t keep = header_end + 1;
  std::size_t line_number = 2;
  while (keep < text.size()) {
    const std::size_t end = text.find('\n', keep);
    if (end == std::string::npos) break;  // a row cut short by an interrupted run
    std::uint64_t step = 0;
    const char* first = text.data() + keep;
    const auto [ptr, error] = std::from_chars(first, text.data() + end, step);
    if (error != std::errc() || ptr == first || (ptr != text.data() + end && *ptr != ','))
      fail("diagnostics file '" + path + "' line " + std::to_string(line_number) + ": cannot read the step");
    if (step > restart_step) break;
    keep = end + 1;
    ++line_number;
  }
  return keep;
}

}  // namespace

DiagnosticsCsv::DiagnosticsCsv(MPI_Comm comm, const std::string& directory, std::vector<std::string> columns,
                               std::optional<std::uint64_t> restart_step)
    : comm_(comm), path_((fs::path(directory) / "diagnostics.csv").string()), columns_(std::move(columns)) {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  run_collective(comm_, [&] {
    check_column_names(columns_);
    if (rank != 0) return;
    std::error_code error;
    fs::create_directories(directory, error);
    if (error) fail("cannot create directory '" + directory + "': " + error.message());
    bool fresh = true;
    if (restart_step && fs::exists(path_, error)) {
      const std::size_t keep = bytes_to_keep(read_whole_file(path_), header(), *restart_step, path_);
      if (keep != std::string::npos) {
        fs::resize_file(path_, keep, error);
        if (error) fail("cannot truncate '" + path_ + "': " + error.message());
        fresh = false;
      }
    }
    file_ = std::fopen(path_.c_str(), fresh ? "wb" : "ab");
    if (file_ == nullptr) fail("cannot open '" + path_ + "' for writing: " + std::strerror(errno));
    if (fresh) {
      const std::string line = header() + "\n";
      if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
        fail("cannot write '" + path_ + "': " + std::strerror(errno));
    }
  });
}

DiagnosticsCsv::~DiagnosticsCsv() {
  if (file_ != nullptr) std::fclose(file_);
}

std::string DiagnosticsCsv::header() const {
  std::string line = "step,time_s";
  for (const auto& name : columns_) line += "," + name;
  return line;
}

void DiagnosticsCsv::write_row(std::uint64_t step, double time, std::span<const double> values) {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  run_collective(comm_, [&] {
    if (values.size() != columns_.size())
      fail("diagnostics: row has " + std::to_string(values.size()) + " values for " + std::to_string(columns_.size()) +
           " columns");
    if (rank != 0) return;
    char number[32];
    const auto end = std::to_chars(number, number + sizeof number, step).ptr;
    std::string line(number, end);
    // Appending piecewise (not "," + text) also avoids a GCC 12 -Wrestrict false positive.
    line += ',';
    line += h5::shortest(time);
    for (double value : values) {
      line += ',';
      line += h5::shortest(value);
    }
    line += '\n';
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
      fail("cannot write '" + path_ + "': " + std::strerror(errno));
  });
}

}  // namespace tfsph
