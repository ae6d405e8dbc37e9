# All of io/ (interference colour, frame output, checkpoints, diagnostics) is one library.
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tfsph_library(io SOURCES ${io_sources} DEPENDS tfsph_particles tfsph_core tfsph_config HDF5::HDF5)
