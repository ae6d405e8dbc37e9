cmake_minimum_required(VERSION 3.25)
project(tfsph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TFSPH_ASAN "Build with AddressSanitizer" OFF)
option(TFSPH_BUILD_TESTS "Build the tests" ON)
option(TFSPH_BUILD_BENCHMARKS "Build the benchmarks" ON)

# Rank-count independence needs IEEE arithmetic in source order: never -ffast-math,
# and no FMA contraction (it would let the compiler fuse differently in different loops).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math)
if(TFSPH_ASAN)
  add_compile_options(-fsanitize=address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "tfsph needs a parallel HDF5 (Debian: libhdf5-openmpi-dev)")
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# Code version baked into checkpoints and logs.
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE TFSPH_GIT_VERSION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TFSPH_GIT_VERSION)
  set(TFSPH_GIT_VERSION "unknown")
endif()

include(cmake/TfsphLibrary.cmake)

# Layers, lowest first: each folder is a library that may use only the ones above it.
add_subdirectory(src/core)
add_subdirectory(src/config)
add_subdirectory(src/particles)
add_subdirectory(src/parallel)
add_subdirectory(src/neighbors)
add_subdirectory(src/engine)
add_subdirectory(src/kernels)
add_subdirectory(src/geometry)
add_subdirectory(src/boundary)
add_subdirectory(src/film)
add_subdirectory(src/bulk)
add_subdirectory(src/transitions)
add_subdirectory(src/io)
add_subdirectory(src/scenes)
add_subdirectory(src/app)

if(TFSPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(cmake/TfsphTesting.cmake)
  add_subdirectory(tests)
endif()
if(TFSPH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
