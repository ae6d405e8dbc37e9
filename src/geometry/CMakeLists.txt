# Local frames, plane fits, analytic test surfaces, OBJ meshes and surface sampling.
tfsph_library(geometry
  SOURCES plane_fit.cpp analytic_surfaces.cpp triangle_mesh.cpp mesh_sampling.cpp perlin_noise.cpp catenoid.cpp
  DEPENDS tfsph_core tfsph_kernels Eigen3::Eigen)
