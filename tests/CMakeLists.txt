# SPDX-License-Identifier: MIT
# One executable per <unit>_test.cc, mirroring src/railid/. Ceres is linked for
# the ceres::Jet derivative tests; NLopt for the dependency checks. Shared
# helpers live in testing/test_util.h (this folder is on the include path).
include(GoogleTest)
file(GLOB_RECURSE RAILID_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# RAILID_TESTS_MATCHING (a regex on the paths below tests/, e.g.
# "^(io|cli)/"): build only those tests (tools/sanitize's CI subset).
set(RAILID_TESTS_MATCHING "" CACHE STRING "Build only the tests whose path below tests/ matches this regex")
if(RAILID_TESTS_MATCHING)
  set(selected)
  foreach(source ${RAILID_TEST_SOURCES})
    file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
    if(relative MATCHES "${RAILID_TESTS_MATCHING}")
      list(APPEND selected ${source})
    endif()
  endforeach()
  set(RAILID_TEST_SOURCES ${selected})
endif()
# *_mpi_test.cc run `mpirun ... identify --mpi`: only in the MPI build.
if(NOT RAILID_WITH_MPI)
  list(FILTER RAILID_TEST_SOURCES EXCLUDE REGEX "_mpi_test\\.cc$")
endif()
foreach(source ${RAILID_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE railid::core Ceres::ceres NLopt::nlopt_cxx
    GTest::gmock GTest::gtest_main railid_warnings)
  target_compile_definitions(${name} PRIVATE
    RAILID_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RAILID_IDENTIFY_PATH="$<TARGET_FILE:identify>")
  add_dependencies(${name} identify)
  if(name STREQUAL "fuzz_corpus_test")
    # The fuzz targets' entry functions, as ordinary code (no libFuzzer).
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz/fuzz_targets.cc)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  endif()
  # The tests' own code is not what they time (benchmarks do that); at -O1
  # the template instantiations in them compile in about half the time.
  target_compile_options(${name} PRIVATE -O1)
  # The distributed tests (and only they: the others keep their compiled
  # objects in an MPI build) see RAILID_WITH_MPI and mpirun's path.
  if(RAILID_WITH_MPI AND name MATCHES "^(task_map|batch|mpi)|_mpi_test$")
    target_link_libraries(${name} PRIVATE railid::mpi)
    target_compile_definitions(${name} PRIVATE
      RAILID_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
  if(RAILID_WITH_MPI AND name STREQUAL "mpi_map_mpi_test")
    target_compile_definitions(${name} PRIVATE
      RAILID_MPI_PROBE_PATH="$<TARGET_FILE:mpi_map_probe>")
    add_dependencies(${name} mpi_map_probe)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
# The program mpi_map_mpi_test runs under mpirun.
if(RAILID_WITH_MPI)
  add_executable(mpi_map_probe ${CMAKE_CURRENT_SOURCE_DIR}/distributed/mpi_map_probe.cc)
  target_link_libraries(mpi_map_probe PRIVATE railid::mpi railid_warnings)
endif()
