# SPDX-License-Identifier: MIT
# An outside project using an installed railid:
#   cmake -S examples/frf_and_fit -B build-example -DCMAKE_PREFIX_PATH=<prefix>
# In railid's own build (add_subdirectory) it links the in-tree targets.
cmake_minimum_required(VERSION 3.25)
project(railid_frf_and_fit LANGUAGES CXX)

if(NOT TARGET railid::railid)
  find_package(railid CONFIG REQUIRED)
endif()

add_executable(frf_and_fit main.cc)
target_compile_features(frf_and_fit PRIVATE cxx_std_17)
target_link_libraries(frf_and_fit PRIVATE railid::railid)
# Where the bundled parameter files and datasets are (overridden by argv[1]).
set(RAILID_EXAMPLE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../datasets"
  CACHE PATH "railid's datasets/ folder")
target_compile_definitions(frf_and_fit PRIVATE
  RAILID_EXAMPLE_DATA_DIR="${RAILID_EXAMPLE_DATA_DIR}")
