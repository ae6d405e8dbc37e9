tfsph_library(core
  SOURCES allocator.cpp error.cpp random.cpp exact_sum.cpp log.cpp
  DEPENDS MPI::MPI_CXX PkgConfig::PETSC)
target_compile_definitions(tfsph_core PUBLIC TFSPH_VERSION="${PROJECT_VERSION}" TFSPH_GIT_VERSION="${TFSPH_GIT_VERSION}")
