# Codimension transitions film <-> bulk (§7.1): the cross-species query, the transition rules,
# and end-to-end conservation, rank independence and restart through the app.
tfsph_unit_test(test_cross_neighbors SOURCES test_cross_neighbors.cpp DEPENDS tfsph_neighbors tfsph_core)
tfsph_unit_test(test_transition_rules SOURCES test_transition_rules.cpp DEPENDS tfsph_transitions)
tfsph_unit_test(test_edge_tension SOURCES test_edge_tension.cpp DEPENDS tfsph_film tfsph_neighbors)
foreach(scenario marangoni rupture rupture_rim rupture_erosion rupture_perforation restart dripping)
  add_test(NAME transitions_${scenario}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_transitions.py ${scenario} ${CMAKE_CURRENT_BINARY_DIR}/${scenario})
  set_tests_properties(transitions_${scenario} PROPERTIES TIMEOUT 300 PROCESSORS 2
    ENVIRONMENT "TFSPH=$<TARGET_FILE:tfsph>;TFSPH_SOURCE_DIR=${PROJECT_SOURCE_DIR};${TFSPH_TEST_ENV}")
endforeach()
# tools/rupture_structures.py (the filament / droplet classifier of docs/validation/rupture.md) on synthetic shapes.
add_test(NAME transitions_rupture_structures_tool
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_rupture_structures.py)
