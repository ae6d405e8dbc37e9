#pragma once
// Rank-0 messages to the terminal and to the run's log file, and PETSc log events.
#include <petscsys.h>

#include <string>

namespace tfsph {

class Log {
 public:
  // Also write every message to this file (rank 0 only). Call once the output directory exists.
  static void open_file(const std::string& path);
  static void close_file();
  // Print on rank 0 of PETSC_COMM_WORLD (and append to the log file).
  static void info(const std::string& line);
  // Print on this rank only, to stderr, prefixed by the rank (for errors found on one rank).
  static void rank_error(const std::string& line);
  // Messages below this level are dropped: 0 quiet, 1 normal, 2 verbose.
  static void set_verbosity(int level);
  static int verbosity();
};

// A PETSc log event registered once by name; `-log_view` shows its time.
PetscLogEvent log_event(const char* name);

// Time a block under a PETSc event: { ScopedEvent e("Neighbours"); ... }.
class ScopedEvent {
 public:
  explicit ScopedEvent(const char* name) : event_(log_event(name)) { PetscLogEventBegin(event_, 0, 0, 0, 0); }
  ~ScopedEvent() { PetscLogEventEnd(event_, 0, 0, 0, 0); }
  ScopedEvent(const ScopedEvent&) = delete;
  ScopedEvent& operator=(const ScopedEvent&) = delete;

 private:
  PetscLogEvent event_;
};

// Wall-clock seconds (MPI_Wtime).
double wall_seconds();

}  // namespace tfsph
