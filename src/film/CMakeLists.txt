# The film (codimension-1) solver: geometry passes (F1) and dynamics (F2), one library.
file(GLOB film_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tfsph_library(film SOURCES ${film_sources}
  DEPENDS tfsph_boundary tfsph_kernels tfsph_geometry tfsph_neighbors tfsph_particles tfsph_config tfsph_core Eigen3::Eigen)
