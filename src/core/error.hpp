#pragma once
// Errors that stop the run with one clear message.
//
// tfsph::Error is a user-facing failure (bad input, a physics limit hit, a corrupt file). It is
// thrown on the rank that found the problem. Code paths that every rank runs together call
// check_collective() so all ranks learn of a failure on any one of them, throw the same Error
// and leave main() cleanly; nothing hangs in a collective that only some ranks reach.
#include <mpi.h>

#include <stdexcept>
#include <string>

namespace tfsph {

// Exit codes of the tfsph executable (documented in docs/running.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitError = 1,        // any error: bad deck, bad file, physics limit, internal check
  kExitUsage = 2,        // bad command line
  kExitSignalled = 3,    // stopped by SIGTERM/SIGUSR1 after writing a checkpoint
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, int exit_code = kExitError)
      : std::runtime_error(message), exit_code_(exit_code) {}
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

// Throw tfsph::Error with this message.
[[noreturn]] void fail(const std::string& message);

// Collective over `comm`: every rank passes its local error message ("" when fine). If any rank
// failed, every rank throws an Error carrying the message of the lowest failing rank, prefixed
// with "rank N: " when the communicator has more than one rank.
void check_collective(MPI_Comm comm, const std::string& local_error);

// Run `body` on every rank; an Error (or std::exception) thrown on some ranks is turned into a
// collective failure, so the caller must reach this point on every rank.
template <class F>
void run_collective(MPI_Comm comm, F&& body) {
  std::string message;
  try {
    body();
  } catch (const std::exception& e) {
    message = e.what();
    if (message.empty()) message = "unknown error";
  }
  check_collective(comm, message);
}

// Check an MPI return code; throws Error naming the call.
void check_mpi(int rc, const char* what);

}  // namespace tfsph
