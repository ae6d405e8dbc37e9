# Solid boundaries as implicit shapes (paper §7.4) and the velocity correction against them.
tfsph_library(boundary SOURCES implicit_solid.cpp solids_from_deck.cpp velocity_correction.cpp
  DEPENDS tfsph_config tfsph_core)
