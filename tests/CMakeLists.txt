# SPDX-License-Identifier: MIT
# One executable per folder of tests/ (tests/<module>/*_test.cc ->
# <module>_tests), mirroring src/railid/: each pays the gtest/gmock/json floor
# and a link once, not once per file; gtest_discover_tests still lists every
# test by name. Ceres is linked for the ceres::Jet derivative tests and the
# Ceres solver tests; NLopt for the dependency checks. Shared helpers live in
# testing/test_util.h (this folder is on the include path).
include(GoogleTest)
file(GLOB_RECURSE RAILID_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# RAILID_TESTS_MATCHING (a regex on the paths below tests/, e.g.
# "^(io|cli)/"): build only those test files (tools/sanitize's CI subset).
set(RAILID_TESTS_MATCHING "" CACHE STRING "Build only the tests whose path below tests/ matches this regex")
# *_mpi_test.cc run `mpirun ... identify --mpi`: only in the MPI build.
if(NOT RAILID_WITH_MPI)
  list(FILTER RAILID_TEST_SOURCES EXCLUDE REGEX "_mpi_test\\.cc$")
endif()
set(RAILID_TEST_MODULES)
foreach(source ${RAILID_TEST_SOURCES})
  file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  if(RAILID_TESTS_MATCHING AND NOT relative MATCHES "${RAILID_TESTS_MATCHING}")
    continue()
  endif()
  string(REGEX REPLACE "/.*" "" module ${relative})
  list(APPEND RAILID_TEST_MODULES ${module})
  list(APPEND RAILID_TESTS_OF_${module} ${source})
endforeach()
list(REMOVE_DUPLICATES RAILID_TEST_MODULES)

foreach(module ${RAILID_TEST_MODULES})
  set(name ${module}_tests)
  add_executable(${name} ${RAILID_TESTS_OF_${module}})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE railid::railid Ceres::ceres NLopt::nlopt_cxx
    GTest::gmock GTest::gtest_main railid_warnings)
  target_compile_definitions(${name} PRIVATE
    RAILID_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RAILID_IDENTIFY_PATH="$<TARGET_FILE:identify>")
  add_dependencies(${name} identify)
  if(module STREQUAL "fuzz")
    # The fuzz targets' entry functions, as ordinary code (no libFuzzer).
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz/fuzz_targets.cc)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  endif()
  # One compilation per folder (a unity build): gtest, gmock, Eigen and json
  # are parsed and their templates instantiated once per folder instead of
  # once per file, about a quarter of the CPU (docs/performance.md). Each
  # test file therefore keeps its helpers in a namespace named after the
  # file, not an anonymous one, so that two files' helpers cannot collide.
  set_target_properties(${name} PROPERTIES
    UNITY_BUILD ${RAILID_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 0)
  # The tests' own code is not what they time (benchmarks do that); at -O1
  # the template instantiations in them compile in about half the time.
  target_compile_options(${name} PRIVATE -O1)
  # The executables with distributed tests (task_map, batch, *_mpi: and only
  # they, the others keep their compiled objects in an MPI build) see
  # RAILID_WITH_MPI and mpirun's path.
  set(uses_mpi FALSE)
  foreach(source ${RAILID_TESTS_OF_${module}})
    get_filename_component(file ${source} NAME_WE)
    if(file MATCHES "^(task_map|batch|mpi)|_mpi_test$")
      set(uses_mpi TRUE)
    endif()
  endforeach()
  if(RAILID_WITH_MPI AND uses_mpi)
    target_link_libraries(${name} PRIVATE railid::mpi)
    target_compile_definitions(${name} PRIVATE
      RAILID_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
  if(RAILID_WITH_MPI AND module STREQUAL "distributed")
    # mpi_map_mpi_test.cc runs this program under mpirun.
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

# The include rule of docs/architecture.md on the source tree, and the
# checker's self-test (planted upward include, cycle, JSON below io, NLopt
# below inference, a flag in the library): in the whole suite, not in a
# RAILID_TESTS_MATCHING subset.
if(NOT RAILID_TESTS_MATCHING)
  add_test(NAME layers.CheckLayers
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR})
  add_test(NAME layers.CheckLayersSelfTest
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers_test.py)
endif()

# The installed package as an outside project uses it (cmake/install.cmake,
# examples/frf_and_fit): install into a prefix of its own, configure and
# build the example against it with this build's toolchain, run it.
if(RAILID_BUILD_EXAMPLES AND NOT RAILID_TESTS_MATCHING)
  add_test(NAME examples.InstalledPackage
    COMMAND ${CMAKE_COMMAND}
      -DBUILD_DIR=${PROJECT_BINARY_DIR}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed_package_test
      -DGENERATOR=${CMAKE_GENERATOR}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DBUILD_TYPE=$<IF:$<CONFIG:>,Release,$<CONFIG>>
      -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
      -P ${PROJECT_SOURCE_DIR}/cmake/test_installed_package.cmake)
  set_tests_properties(examples.InstalledPackage PROPERTIES TIMEOUT 600)
endif()
