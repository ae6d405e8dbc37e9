# End-to-end tests of the executable, at 1, 2 and 3 ranks.
foreach(np 1 2 3)
  add_test(NAME app_cli.np${np}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py ${np} ${CMAKE_CURRENT_BINARY_DIR}/cli_np${np})
  set_tests_properties(app_cli.np${np} PROPERTIES TIMEOUT 600 PROCESSORS ${np}
    ENVIRONMENT "TFSPH=$<TARGET_FILE:tfsph>;TFSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};${TFSPH_TEST_ENV}")
endforeach()
foreach(scenario ranks signals refusals)
  add_test(NAME app_restart_${scenario}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.py ${scenario} ${CMAKE_CURRENT_BINARY_DIR}/restart_${scenario})
  set_tests_properties(app_restart_${scenario} PROPERTIES TIMEOUT 600 PROCESSORS 2
    ENVIRONMENT "TFSPH=$<TARGET_FILE:tfsph>;TFSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};${TFSPH_TEST_ENV}")
endforeach()
add_test(NAME app_restart_ranks_bubble
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.py ranks ${CMAKE_CURRENT_BINARY_DIR}/restart_bubble oscillating_bubble)
set_tests_properties(app_restart_ranks_bubble PROPERTIES TIMEOUT 600 PROCESSORS 2
  ENVIRONMENT "TFSPH=$<TARGET_FILE:tfsph>;TFSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};${TFSPH_TEST_ENV}")
add_test(NAME app_restart_ranks_rim
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.py ranks ${CMAKE_CURRENT_BINARY_DIR}/restart_rim rim_reseed)
set_tests_properties(app_restart_ranks_rim PROPERTIES TIMEOUT 600 PROCESSORS 2
  ENVIRONMENT "TFSPH=$<TARGET_FILE:tfsph>;TFSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};${TFSPH_TEST_ENV}")
