tfsph_unit_test(test_kernels SOURCES test_kernels.cpp DEPENDS tfsph_kernels)
