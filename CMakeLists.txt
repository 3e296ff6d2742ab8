# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(railid VERSION 0.1.0 DESCRIPTION "Hybrid vehicle-track model: exact moving-frame solution, identification and design" LANGUAGES CXX)

option(RAILID_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(RAILID_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(RAILID_WERROR "Treat compiler warnings as errors" OFF)
option(RAILID_WITH_MPI "Distributed runs with MPI (identify batch --mpi; needs OpenMPI)" OFF)
option(RAILID_BUILD_EXAMPLES "Build examples/ against the in-tree library, and test them against an installed copy" ${PROJECT_IS_TOP_LEVEL})
option(RAILID_UNITY_BUILD "Compile each folder of tests/ as one unit, and io, inference, workflows and identify/ in units of eight (docs/performance.md)" ON)
option(RAILID_USE_LLD "Link with lld (-fuse-ld=lld): about 3x faster links (docs/performance.md)" OFF)
option(RAILID_BUILD_FUZZERS "Build the libFuzzer programs in fuzz/ (clang only)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Ceres 2.1 REQUIRED)
# The C++ build of NLopt: the plain find_package(NLopt) picks the C build,
# where GN_AGS and GD_STOGO are not compiled.
find_package(NLopt 2.7 CONFIG REQUIRED
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt's C++ build (NLopt::nlopt_cxx, Debian libnlopt-cxx-dev) is required")
endif()
# Only looked for when asked: the default build needs no MPI installed.
if(RAILID_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# CMAKE_LINKER_TYPE is CMake 3.29; this is the 3.25 way.
if(RAILID_USE_LLD)
  add_link_options(-fuse-ld=lld)
endif()

add_library(railid_warnings INTERFACE)
target_compile_options(railid_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${RAILID_WERROR}>:-Werror>)

if(RAILID_BUILD_FUZZERS)
  # Only the loaders and their fuzz programs: the library, the CLI and the
  # tests are the normal build's (tools/fuzz, docs/hardening.md).
  add_subdirectory(fuzz)
  return()
endif()

add_subdirectory(src)
add_subdirectory(identify)
include(cmake/install.cmake)
# The outside-project example, built here against the in-tree targets (the
# ctest test examples.InstalledPackage builds it against an installed copy).
if(RAILID_BUILD_EXAMPLES)
  add_subdirectory(examples/frf_and_fit)
endif()

if(RAILID_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED)
  add_subdirectory(tests)
endif()
if(RAILID_BUILD_BENCHMARKS)
  find_package(benchmark 1.7 REQUIRED)
  add_subdirectory(bench)
endif()
