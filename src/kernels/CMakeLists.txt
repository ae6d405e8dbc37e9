# SPH kernels: inline 2D (film tangent plane) and 3D (bulk) forms, plus by-name dispatch.
tfsph_library(kernels SOURCES kernel_kind.cpp DEPENDS tfsph_core)
