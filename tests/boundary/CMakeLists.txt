# Implicit solids, the deck table `boundaries` and the velocity correction (paper §7.4).
tfsph_unit_test(test_boundary SOURCES test_implicit_solid.cpp test_velocity_correction.cpp
  DEPENDS tfsph_boundary tfsph_config)
