# Neighbour search: the cell-by-cell list builder against the row-by-row one it replaced, with
# its AVX2 distance filter and (TFSPH_FILM_SIMD=0) its scalar loops.
tfsph_unit_test(test_cell_list SOURCES test_cell_list.cpp DEPENDS tfsph_neighbors tfsph_core)
add_test(NAME test_cell_list_scalar COMMAND test_cell_list)
set_tests_properties(test_cell_list_scalar PROPERTIES TIMEOUT 120 ENVIRONMENT "${TFSPH_TEST_ENV};TFSPH_FILM_SIMD=0")
