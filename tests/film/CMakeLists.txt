# Film dynamics tests (F2). Geometry (F1) is tested in tests/film_geometry.
add_library(film_test_support STATIC film_test_support.cpp)
target_link_libraries(film_test_support PUBLIC tfsph_film tfsph_neighbors)
target_include_directories(film_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

tfsph_unit_test(test_film_operators SOURCES test_film_operators.cpp DEPENDS film_test_support)
tfsph_unit_test(test_film_forces SOURCES test_film_forces.cpp DEPENDS film_test_support)
tfsph_unit_test(test_film_transport SOURCES test_film_transport.cpp DEPENDS film_test_support)
tfsph_unit_test(test_film_advected_blend SOURCES test_film_advected_blend.cpp DEPENDS film_test_support)
tfsph_unit_test(test_film_simd SOURCES test_film_simd.cpp DEPENDS film_test_support)
tfsph_unit_test(test_ldlt5 SOURCES test_ldlt5.cpp DEPENDS film_test_support)
tfsph_mpi_test(test_film_solver SOURCES test_film_solver.cpp DEPENDS film_test_support RANKS 1)

# Validation cases: small versions in ctest, full size through tools/film_validation.sh.
add_library(film_validation_cases STATIC validation_cases.cpp)
target_link_libraries(film_validation_cases PUBLIC film_test_support)
add_executable(film_validation film_validation.cpp)
target_link_libraries(film_validation PRIVATE film_validation_cases)
# One ctest entry per validation, so `ctest -j` runs them side by side.
add_executable(test_film_validation test_film_validation.cpp ${PROJECT_SOURCE_DIR}/tests/mpi_test_main.cpp)
target_link_libraries(test_film_validation PRIVATE film_validation_cases GTest::gtest)
foreach(case FlatFilmAtRestStaysAtRest HeightPressureWithoutOffsetKeepsTheDistributionEven ThicknessBumpSpreads
             FreeFlatFilmConservesMomentum CapillaryWaveOnABubble ClosedBubbleKeepsItsRadius
             AdvectedHeightFollowsNumericalHeight)
  add_test(NAME test_film_validation.${case}
    COMMAND ${MPIEXEC_EXECUTABLE} ${TFSPH_MPIEXEC_FLAGS} -n 1 $<TARGET_FILE:test_film_validation>
            --gtest_filter=FilmValidation.${case})
  set_tests_properties(test_film_validation.${case} PROPERTIES TIMEOUT 300 ENVIRONMENT "${TFSPH_TEST_ENV}")
endforeach()
tfsph_mpi_test(test_film_ranks SOURCES test_film_ranks.cpp DEPENDS film_test_support tfsph_engine RANKS 1 2 3)
# Rims, walls and reseeding (§7.3, §7.4).
# One ctest entry per case (the gravity case runs 2 × 1000 steps), so each stays well under 30 s.
add_executable(test_film_boundaries test_film_boundaries.cpp ${PROJECT_SOURCE_DIR}/tests/mpi_test_main.cpp)
target_link_libraries(test_film_boundaries PRIVATE film_test_support tfsph_boundary GTest::gtest)
foreach(case StraightEdgeHeightWithinTwoPercent CircularRimHeight FilmAtRestInARimStaysAtRest
             DiskUnderGravityInARimWithReseeding ReseedIdsAndSchedule ReseedChildrenAreUnbiasedAndKeyed
             RestartWithReseedingIsBitwise ReseedingInputIsChecked CurvatureAndDiffusionTreatRimNeighbours)
  add_test(NAME test_film_boundaries.${case}
    COMMAND ${MPIEXEC_EXECUTABLE} ${TFSPH_MPIEXEC_FLAGS} -n 1 $<TARGET_FILE:test_film_boundaries>
            --gtest_filter=FilmBoundaries.${case})
  set_tests_properties(test_film_boundaries.${case} PROPERTIES TIMEOUT 300 ENVIRONMENT "${TFSPH_TEST_ENV}")
endforeach()
tfsph_mpi_test(test_film_rim_ranks SOURCES test_film_rim_ranks.cpp DEPENDS film_test_support tfsph_engine RANKS 1 2 3)
tfsph_unit_test(test_normal_damping SOURCES test_normal_damping.cpp DEPENDS tfsph_film)
