#pragma once
// directory/diagnostics.csv: one row per output frame, written by rank 0 and flushed per row.
// Columns: step, time_s, then the scene's columns (units in the names, e.g. volume_b0_m3).
// Numbers are in shortest round-trip form (std::to_chars), so a value reads back bit-exact.
#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tfsph {

class DiagnosticsCsv {
 public:
  // Collective. Without restart_step: (re)creates the file with the header row. With it: an
  // existing file must have the same header; rows with step > *restart_step (and a partial
  // last line from an interrupted run) are cut off and new rows are appended. A missing or
  // empty file on restart is started afresh. Column names: non-empty, unique, no ',', '"' or
  // line breaks, and not "step" / "time_s".
  DiagnosticsCsv(MPI_Comm comm, const std::string& directory, std::vector<std::string> columns,
                 std::optional<std::uint64_t> restart_step = std::nullopt);
  ~DiagnosticsCsv();
  DiagnosticsCsv(const DiagnosticsCsv&) = delete;
  DiagnosticsCsv& operator=(const DiagnosticsCsv&) = delete;

  // Collective; rank 0's arguments are written. values.size() must equal columns().size().
  void write_row(std::uint64_t step, double time, std::span<const double> values);

  const std::vector<std::string>& columns() const { return columns_; }  // without step, time_s
  const std::string& path() const { return path_; }
  std::string header() const;  // the header line, without the newline

 private:
  MPI_Comm comm_;
  std::string path_;
  std::vector<std::string> columns_;
  std::FILE* file_ = nullptr;  // rank 0
};

}  // namespace tfsph
