tfsph_library(parallel SOURCES decomposition.cpp halo.cpp migration.cpp DEPENDS tfsph_particles tfsph_core)
