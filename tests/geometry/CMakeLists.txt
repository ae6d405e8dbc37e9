tfsph_unit_test(test_geometry
  SOURCES test_local_frame.cpp test_analytic_surfaces.cpp test_triangle_mesh.cpp test_mesh_sampling.cpp test_perlin_noise.cpp test_catenoid.cpp test_symmetric_eigen3.cpp
  DEPENDS tfsph_geometry tfsph_neighbors)
target_compile_definitions(test_geometry PRIVATE TFSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
