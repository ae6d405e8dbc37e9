file(GLOB config_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tfsph_library(config SOURCES ${config_sources} DEPENDS tfsph_core yaml-cpp)
