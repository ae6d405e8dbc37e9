# The volumetric (codimension-0) SPH solver of §7.1: WCSPH with Akinci et al. 2013 surface tension.
file(GLOB bulk_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tfsph_library(bulk SOURCES ${bulk_sources}
  DEPENDS tfsph_boundary tfsph_kernels tfsph_geometry tfsph_engine tfsph_neighbors tfsph_particles tfsph_config tfsph_core)
