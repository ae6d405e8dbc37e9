# Test registration. Every MPI test runs at each rank count in RANKS (default 1 2 3).
# Open MPI runs as root only with --allow-run-as-root; 3 ranks on 2 cores need --oversubscribe.
# OMPI_MCA_io=romio321: Open MPI 4.1's default ompio hangs in collective HDF5 writes (HDF5 1.10).
set(TFSPH_MPIEXEC_FLAGS --allow-run-as-root --oversubscribe --bind-to none)
set(TFSPH_TEST_ENV "OMPI_MCA_io=romio321;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_btl_vader_single_copy_mechanism=none")

# tfsph_unit_test(<name> SOURCES ... DEPENDS ...): a serial GoogleTest executable.
function(tfsph_unit_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} ENVIRONMENT "${TFSPH_TEST_ENV}")
endfunction()

# tfsph_mpi_test(<name> SOURCES ... DEPENDS ... [RANKS 1 2 3]): a GoogleTest executable with an
# MPI main (tests/mpi_test_main.cpp), registered as <name>.np<N> for each rank count.
function(tfsph_mpi_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPENDS;RANKS" ${ARGN})
  if(NOT ARG_RANKS)
    set(ARG_RANKS 1 2 3)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/tests/mpi_test_main.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest)
  foreach(np IN LISTS ARG_RANKS)
    add_test(NAME ${name}.np${np}
      COMMAND ${MPIEXEC_EXECUTABLE} ${TFSPH_MPIEXEC_FLAGS} -n ${np} $<TARGET_FILE:${name}>)
    set_tests_properties(${name}.np${np} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
      PROCESSORS ${np} ENVIRONMENT "${TFSPH_TEST_ENV}")
  endforeach()
endfunction()
