tfsph_library(engine SOURCES engine.cpp time_driver.cpp DEPENDS tfsph_parallel tfsph_neighbors tfsph_particles tfsph_core)
