# The time driver: frame times hit exactly, interval times after a restart.
tfsph_unit_test(test_time_driver SOURCES test_time_driver.cpp DEPENDS tfsph_engine)
