#include "core/error.hpp"

#include <vector>

namespace tfsph {

void fail(const std::string& message) { throw Error(message); }

void check_mpi(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw Error(std::string("MPI call ") + what + " failed: " + std::string(text, len));
}

void check_collective(MPI_Comm comm, const std::string& local_error) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  // Lowest failing rank wins, so the message is the same on every rank and for every run.
  int mine = local_error.empty() ? size : rank;
  int first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  int length = rank == first ? static_cast<int>(local_error.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, first, comm);
  std::string message(static_cast<size_t>(length), '\0');
  if (rank == first) message = local_error;
  MPI_Bcast(message.data(), length, MPI_CHAR, first, comm);
  if (size > 1 && message.rfind("rank ", 0) != 0) message = "rank " + std::to_string(first) + ": " + message;
  throw Error(message);
}

}  // namespace tfsph
