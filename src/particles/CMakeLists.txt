tfsph_library(particles
  SOURCES field_registry.cpp particle_set.cpp
  DEPENDS tfsph_core)
