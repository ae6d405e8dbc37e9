tfsph_unit_test(test_config SOURCES test_deck_errors.cpp test_deck_values.cpp test_deck_reference.cpp DEPENDS tfsph_config)
# The reference test compares docs/deck.md in the source tree with deck_reference_markdown().
target_compile_definitions(test_config PRIVATE TFSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
