# Every deck in input/ runs a few steps at 2 ranks and matches tests/regression/references.json.
# Regenerate (only for an intended change of results, saying why in the commit):
#   /usr/bin/python3 tests/regression/run_decks.py build build/regression --update
add_test(NAME regression_decks
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_decks.py ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(regression_decks PROPERTIES TIMEOUT 900 PROCESSORS 2 ENVIRONMENT "${TFSPH_TEST_ENV}")
