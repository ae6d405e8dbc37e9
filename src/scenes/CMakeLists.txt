file(GLOB scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tfsph_library(scenes SOURCES ${scene_sources} DEPENDS tfsph_transitions tfsph_film tfsph_bulk tfsph_geometry tfsph_io tfsph_engine tfsph_config tfsph_core)
