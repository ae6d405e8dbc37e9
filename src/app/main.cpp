// tfsph: thin-film SPH. Start PETSc and MPI, read the deck on rank 0 and share it, run.
#include <mpi.h>
#include <petscsys.h>

#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/command_line.hpp"
#include "app/simulation.hpp"
#include "config/deck_schema.hpp"
#include "core/allocator.hpp"
#include "core/error.hpp"
#include "core/log.hpp"

using namespace tfsph;

namespace {

// Rank 0 reads the file; every rank gets the text (or the same error).
std::string read_deck_text(MPI_Comm comm, const std::string& path) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string text, problem;
  if (rank == 0) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      problem = "cannot read deck '" + path + "': " + std::strerror(errno);
    } else {
      std::ostringstream buffer;
      buffer << in.rdbuf();
      text = buffer.str();
    }
  }
  check_collective(comm, problem);
  unsigned long long length = text.size();
  MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
  text.resize(length);
  MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, comm);
  return text;
}

// Entries of the deck's petsc: section go into PETSc's options database unless the command
// line already set them (the command line wins).
void insert_deck_petsc_options(const Deck& deck) {
  for (const auto& [name, value] : deck.petsc_options()) {
    PetscBool given = PETSC_FALSE;
    PetscOptionsHasName(nullptr, nullptr, name.c_str(), &given);
    if (!given) PetscOptionsSetValue(nullptr, name.c_str(), value.empty() ? nullptr : value.c_str());
  }
}

int run_tfsph(const CommandLine& command_line) {
  MPI_Comm comm = PETSC_COMM_WORLD;
  if (command_line.help) {
    Log::info(usage_text());
    return kExitOk;
  }
  if (command_line.version) {
    Log::info(std::string("tfsph ") + TFSPH_VERSION + " (" + TFSPH_GIT_VERSION + ")");
    return kExitOk;
  }
  if (command_line.help_deck) {
    // Printed as is: docs/deck.md is exactly this text (a test compares them).
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    if (rank == 0) std::cout << (*command_line.help_deck == "markdown" ? deck_reference_markdown() : deck_reference_text()) << std::flush;
    return kExitOk;
  }
  Deck deck = [&] {
    const std::string text = read_deck_text(comm, command_line.deck_path);
    // Every rank parses the same text, so every rank throws the same error.
    return Deck::from_text(text, command_line.deck_path, command_line.overrides);
  }();
  if (command_line.check_only) {
    Log::info("deck OK: " + command_line.deck_path + " (scene " + deck.string("scene.type") + ")");
    return kExitOk;
  }
  insert_deck_petsc_options(deck);
  Simulation simulation(comm, std::move(deck), command_line);
  return simulation.run();
}

}  // namespace

int main(int argc, char** argv) {
  configure_allocator();  // before MPI and PETSc allocate (core/allocator.hpp says why)
  CommandLine command_line;
  int exit_code = kExitOk;
  std::string usage_problem;
  try {
    command_line = parse_command_line(argc, argv);
  } catch (const Error& e) {
    usage_problem = e.what();
    exit_code = e.exit_code();
  }
  // PETSc sees only the arguments that are not ours.
  std::vector<char*> petsc_argv;
  for (auto& a : command_line.petsc_arguments) petsc_argv.push_back(a.data());
  if (petsc_argv.empty()) petsc_argv.push_back(argv[0]);
  int petsc_argc = static_cast<int>(petsc_argv.size());
  petsc_argv.push_back(nullptr);
  char** petsc_argv_ptr = petsc_argv.data();
  if (PetscInitialize(&petsc_argc, &petsc_argv_ptr, nullptr, nullptr) != 0) {
    std::cerr << "tfsph: error: PETSc failed to start\n";
    return kExitError;
  }
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (!usage_problem.empty()) {
    if (rank == 0) std::cerr << "tfsph: " << usage_problem;
  } else {
    try {
      exit_code = run_tfsph(command_line);
    } catch (const Error& e) {
      // Collective errors reach every rank: rank 0 prints the one message.
      if (rank == 0) std::cerr << "tfsph: error: " << e.what() << std::endl;
      exit_code = e.exit_code();
    } catch (const std::exception& e) {
      // An error only this rank found, outside a collective check: stop every rank.
      std::cerr << "tfsph: error on rank " << rank << ": " << e.what() << std::endl;
      MPI_Abort(PETSC_COMM_WORLD, kExitError);
    }
  }
  PetscFinalize();
  return exit_code;
}
