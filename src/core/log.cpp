#include "core/log.hpp"

#include <mpi.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

namespace tfsph {

namespace {
std::unique_ptr<std::ofstream>& log_file() {
  static std::unique_ptr<std::ofstream> file;
  return file;
}
int g_verbosity = 1;
int world_rank() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) return 0;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}
}  // namespace

void Log::open_file(const std::string& path) {
  if (world_rank() != 0) return;
  log_file() = std::make_unique<std::ofstream>(path, std::ios::app);
}

void Log::close_file() { log_file().reset(); }

void Log::info(const std::string& line) {
  if (world_rank() != 0) return;
  if (g_verbosity > 0) {
    std::cout << line << '\n';
    std::cout.flush();
  }
  if (log_file()) *log_file() << line << '\n' << std::flush;
}

void Log::rank_error(const std::string& line) { std::cerr << "[rank " << world_rank() << "] " << line << std::endl; }

void Log::set_verbosity(int level) { g_verbosity = level; }
int Log::verbosity() { return g_verbosity; }

PetscLogEvent log_event(const char* name) {
  static std::map<std::string, PetscLogEvent> events;
  static PetscClassId class_id = 0;
  auto it = events.find(name);
  if (it != events.end()) return it->second;
  if (!class_id) PetscClassIdRegister("tfsph", &class_id);
  PetscLogEvent event = 0;
  PetscLogEventRegister(name, class_id, &event);
  events.emplace(name, event);
  return event;
}

double wall_seconds() { return MPI_Wtime(); }

}  // namespace tfsph
