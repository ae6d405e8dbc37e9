tfsph_library(app SOURCES command_line.cpp signals.cpp simulation.cpp
  DEPENDS tfsph_scenes tfsph_io tfsph_engine tfsph_config tfsph_core)
add_executable(tfsph main.cpp)
target_link_libraries(tfsph PRIVATE tfsph_app)
set_target_properties(tfsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
