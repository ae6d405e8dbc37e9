tfsph_mpi_test(test_core SOURCES test_random.cpp test_exact_sum.cpp test_collective_error.cpp DEPENDS tfsph_core)
