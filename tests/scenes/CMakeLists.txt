tfsph_mpi_test(test_kinematic SOURCES test_kinematic.cpp DEPENDS tfsph_scenes)
tfsph_unit_test(test_rim_scenes SOURCES test_rim_scenes.cpp DEPENDS tfsph_scenes)
# The catenoid deck at reduced size through the executable at 1 and 2 ranks: error to the analytic
# catenoid < 0.06 up to the Laplace limit, curvature, pinch-off (about 10 s each on an idle machine).
foreach(ranks 1 2)
  add_test(NAME scenes_catenoid_run.np${ranks}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_catenoid_run.py ${CMAKE_CURRENT_BINARY_DIR}/catenoid_run_np${ranks} ${ranks})
  set_tests_properties(scenes_catenoid_run.np${ranks} PROPERTIES TIMEOUT 300 PROCESSORS ${ranks}
    ENVIRONMENT "TFSPH=$<TARGET_FILE:tfsph>;TFSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};${TFSPH_TEST_ENV}")
endforeach()
# Each rim deck 1000 steps at reduced size on 2 ranks: no film particle inside a rim, frame or plane.
add_test(NAME scenes_rim_no_crossing
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rim_no_crossing.py ${CMAKE_CURRENT_BINARY_DIR}/rim_no_crossing)
set_tests_properties(scenes_rim_no_crossing PROPERTIES TIMEOUT 300 PROCESSORS 2
  ENVIRONMENT "TFSPH=$<TARGET_FILE:tfsph>;TFSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};${TFSPH_TEST_ENV}")
# The Newton profile at reduced size (R/Δx = 12.5) through the executable: Couder's decay length.
add_test(NAME scenes_newton_profile_run
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_newton_profile_run.py ${CMAKE_CURRENT_BINARY_DIR}/newton_profile_run)
set_tests_properties(scenes_newton_profile_run PROPERTIES TIMEOUT 400 PROCESSORS 2
  ENVIRONMENT "TFSPH=$<TARGET_FILE:tfsph>;TFSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};${TFSPH_TEST_ENV}")
