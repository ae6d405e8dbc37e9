// diagnostics.csv: header, shortest round-trip numbers, restart truncation.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/diagnostics_csv.hpp"
#include "io_test_util.hpp"

namespace tfsph {
namespace {

using test::rank_of;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::vector<std::string> kColumns = {"kinetic_energy_J", "volume_b0_m3"};

TEST(DiagnosticsCsv, HeaderAndRoundTripNumbers) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "csv_fresh");
  const std::vector<double> awkward = {0.1, 1.0 / 3.0, 4.9406564584124654e-324, -0.0, 1e300, 123456789.0, 2.5e-7};
  {
    DiagnosticsCsv csv(MPI_COMM_WORLD, dir, kColumns);
    EXPECT_EQ(csv.header(), "step,time_s,kinetic_energy_J,volume_b0_m3");
    for (std::size_t i = 0; i + 1 < awkward.size(); ++i) {
      const double row[2] = {awkward[i], awkward[i + 1]};
      csv.write_row(10 * i, 0.04 * static_cast<double>(i), row);
    }
    // Flushed per row: the file is complete while the writer is still open.
    if (rank_of(MPI_COMM_WORLD) == 0) {
      std::istringstream lines(read_text(dir + "/diagnostics.csv"));
      std::string line;
      std::getline(lines, line);
      EXPECT_EQ(line, csv.header());
      std::size_t i = 0;
      while (std::getline(lines, line)) {
        std::vector<std::string> cells;
        std::stringstream cell_stream(line);
        for (std::string cell; std::getline(cell_stream, cell, ',');) cells.push_back(cell);
        ASSERT_EQ(cells.size(), 4u) << line;
        EXPECT_EQ(cells[0], std::to_string(10 * i));
        // Shortest round trip: parsing gives back the same bits.
        EXPECT_TRUE(test::same_bits(std::strtod(cells[2].c_str(), nullptr), awkward[i])) << cells[2];
        EXPECT_TRUE(test::same_bits(std::strtod(cells[3].c_str(), nullptr), awkward[i + 1])) << cells[3];
        ++i;
      }
      EXPECT_EQ(i, awkward.size() - 1);
      const std::string text = read_text(dir + "/diagnostics.csv");
      EXPECT_NE(text.find("\n0,0,0.1,0.3333333333333333\n"), std::string::npos) << text;
      EXPECT_NE(text.find(",5e-324,-0\n"), std::string::npos) << text;
    }
  }
  // A fresh run (no restart) starts the file again.
  { DiagnosticsCsv again(MPI_COMM_WORLD, dir, kColumns); }
  if (rank_of(MPI_COMM_WORLD) == 0) {
    EXPECT_EQ(read_text(dir + "/diagnostics.csv"), "step,time_s,kinetic_energy_J,volume_b0_m3\n");
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(DiagnosticsCsv, RestartCutsBackAndAppends) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "csv_restart");
  {
    DiagnosticsCsv csv(MPI_COMM_WORLD, dir, kColumns);
    for (std::uint64_t step : {0, 10, 20, 30}) {
      const double row[2] = {static_cast<double>(step), 1.0};
      csv.write_row(step, static_cast<double>(step) / 100.0, row);
    }
  }
  // The killed run also left half a row.
  if (rank_of(MPI_COMM_WORLD) == 0) std::ofstream(dir + "/diagnostics.csv", std::ios::app) << "40,0.4,4";
  MPI_Barrier(MPI_COMM_WORLD);
  {
    DiagnosticsCsv csv(MPI_COMM_WORLD, dir, kColumns, std::uint64_t{20});
    const double row[2] = {25.0, 2.0};
    csv.write_row(25, 0.25, row);
  }
  if (rank_of(MPI_COMM_WORLD) == 0) {
    EXPECT_EQ(read_text(dir + "/diagnostics.csv"),
              "step,time_s,kinetic_energy_J,volume_b0_m3\n0,0,0,1\n10,0.1,10,1\n20,0.2,20,1\n25,0.25,25,2\n");
  }
  // Restarting before the first row keeps only the header.
  { DiagnosticsCsv csv(MPI_COMM_WORLD, dir, kColumns, std::uint64_t{0}); }
  if (rank_of(MPI_COMM_WORLD) == 0) {
    EXPECT_EQ(read_text(dir + "/diagnostics.csv"), "step,time_s,kinetic_energy_J,volume_b0_m3\n0,0,0,1\n");
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(DiagnosticsCsv, RestartWithoutFileStartsFresh) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "csv_restart_missing");
  {
    DiagnosticsCsv csv(MPI_COMM_WORLD, dir, kColumns, std::uint64_t{100});
    const double row[2] = {1.0, 2.0};
    csv.write_row(110, 1.5, row);
  }
  if (rank_of(MPI_COMM_WORLD) == 0) {
    EXPECT_EQ(read_text(dir + "/diagnostics.csv"), "step,time_s,kinetic_energy_J,volume_b0_m3\n110,1.5,1,2\n");
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(DiagnosticsCsv, ErrorsAreClearEverywhere) {
  const std::string dir = test::scratch_directory(MPI_COMM_WORLD, "csv_errors");
  { DiagnosticsCsv csv(MPI_COMM_WORLD, dir, kColumns); }
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { DiagnosticsCsv csv(MPI_COMM_WORLD, dir, {"kinetic_energy_J"}, std::uint64_t{5}); },
      "move it away to restart");
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { DiagnosticsCsv csv(MPI_COMM_WORLD, dir, {"a,b"}); }, "column name 'a,b'");
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { DiagnosticsCsv csv(MPI_COMM_WORLD, dir, {"x", "x"}); }, "column 'x' is reserved or given twice");
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { DiagnosticsCsv csv(MPI_COMM_WORLD, dir, {"time_s"}); }, "column 'time_s' is reserved");
  DiagnosticsCsv csv(MPI_COMM_WORLD, dir, kColumns);
  const double one[1] = {1.0};
  test::expect_error_everywhere(MPI_COMM_WORLD, [&] { csv.write_row(1, 0.0, one); }, "row has 1 values for 2 columns");
  // A row whose step cannot be read is not silently dropped.
  if (rank_of(MPI_COMM_WORLD) == 0) std::ofstream(dir + "/diagnostics.csv", std::ios::app) << "oops,1,2,3\n";
  MPI_Barrier(MPI_COMM_WORLD);
  test::expect_error_everywhere(
      MPI_COMM_WORLD, [&] { DiagnosticsCsv restarted(MPI_COMM_WORLD, dir, kColumns, std::uint64_t{5}); },
      "line 2: cannot read the step");
}

}  // namespace
}  // namespace tfsph
