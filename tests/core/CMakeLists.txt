tfsph_mpi_test(test_core SOURCES test_random.cpp test_exact_sum.cpp test_collective_error.cpp DEPENDS tfsph_core)
tfsph_unit_test(test_allocator SOURCES test_allocator.cpp DEPENDS tfsph_core)
