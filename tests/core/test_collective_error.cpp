#include <gtest/gtest.h>
#include <mpi.h>

#include "core/error.hpp"

using namespace tfsph;

// A failure found on one rank only reaches every rank, with that rank's message.
TEST(CollectiveError, FailureOnOneRankStopsAll) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int failing = size - 1;
  std::string caught;
  try {
    run_collective(MPI_COMM_WORLD, [&] {
      if (rank == failing) fail("particle 17 is faster than run.max_speed");
    });
  } catch (const Error& e) {
    caught = e.what();
  }
  const std::string expected =
      size > 1 ? "rank " + std::to_string(failing) + ": particle 17 is faster than run.max_speed"
               : "particle 17 is faster than run.max_speed";
  EXPECT_EQ(caught, expected);
  // Afterwards the communicator still works: nobody is stuck in a collective.
  int one = 1, total = 0;
  MPI_Allreduce(&one, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, size);
}

TEST(CollectiveError, LowestFailingRankWins) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::string caught;
  try {
    check_collective(MPI_COMM_WORLD, "error on rank " + std::to_string(rank));
  } catch (const Error& e) {
    caught = e.what();
  }
  EXPECT_EQ(caught, size > 1 ? "rank 0: error on rank 0" : "error on rank 0");
  EXPECT_NO_THROW(check_collective(MPI_COMM_WORLD, ""));
}
