# Codimension transitions film <-> bulk (paper §7.1): plain functions + a small driver.
tfsph_library(transitions SOURCES transitions.cpp DEPENDS tfsph_film tfsph_bulk tfsph_engine tfsph_neighbors tfsph_config tfsph_core)
