# The bulk (volumetric) solver: operators, and the cube-relaxation validation at reduced size.
tfsph_unit_test(test_bulk_operators SOURCES test_bulk_operators.cpp DEPENDS tfsph_bulk)
tfsph_unit_test(test_bulk_adhesion SOURCES test_bulk_adhesion.cpp DEPENDS tfsph_bulk)
tfsph_mpi_test(test_bulk_relaxation SOURCES test_bulk_relaxation.cpp DEPENDS tfsph_bulk tfsph_engine Eigen3::Eigen RANKS 1 2 3)
add_test(NAME bulk_restart
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_bulk_restart.py ${CMAKE_CURRENT_BINARY_DIR}/restart)
set_tests_properties(bulk_restart PROPERTIES TIMEOUT 600 PROCESSORS 2
  ENVIRONMENT "TFSPH=$<TARGET_FILE:tfsph>;TFSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};${TFSPH_TEST_ENV}")
tfsph_mpi_test(test_bulk_sheet_tearing SOURCES test_bulk_sheet_tearing.cpp DEPENDS tfsph_bulk tfsph_engine RANKS 1 2 3)
tfsph_mpi_test(test_bulk_thin_patches SOURCES test_bulk_thin_patches.cpp DEPENDS tfsph_bulk tfsph_engine Eigen3::Eigen RANKS 1 2 3)
