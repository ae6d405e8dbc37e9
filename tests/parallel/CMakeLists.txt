tfsph_mpi_test(test_parallel SOURCES test_engine.cpp DEPENDS tfsph_engine)
