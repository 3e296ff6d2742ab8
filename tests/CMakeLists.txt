# SPDX-License-Identifier: MIT
# One executable per <unit>_test.cc, mirroring src/railid/. Ceres is linked for
# the ceres::Jet derivative tests; NLopt for the dependency checks. Shared
# helpers live in testing/test_util.h (this folder is on the include path).
include(GoogleTest)
file(GLOB_RECURSE RAILID_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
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
  # The tests' own code is not what they time (benchmarks do that); at -O1
  # the template instantiations in them compile in about half the time.
  target_compile_options(${name} PRIVATE -O1)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
