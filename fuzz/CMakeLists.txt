# SPDX-License-Identifier: MIT
# libFuzzer programs, one per target of fuzz_targets.cc (docs/hardening.md);
# tools/fuzz builds and runs them. The targets link a copy of only the
# library sources the loaders need (22 of the library's), compiled with
# the fuzzer's coverage instrumentation and ASan + UBSan: the rest (spectra,
# FE engine, identification) is template-heavy code the loaders never reach.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR
    "RAILID_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
    "configure with -DCMAKE_CXX_COMPILER=clang++ (tools/fuzz does)")
endif()

set(RAILID_FUZZ_SANITIZERS address,undefined)
set(RAILID_FUZZ_LOADER_SOURCES
  core/error.cc
  core/names.cc
  core/parse.cc
  data/band.cc
  data/dataset.cc
  design/algorithms.cc
  design/quantity_table.cc
  design/study.cc
  fe/fe_support.cc
  io/csv_import.cc
  io/csv_rows.cc
  io/dataset_json.cc
  io/fe_support_json.cc
  io/irregularity_json.cc
  io/json_input.cc
  io/params_json.cc
  io/sampled_profile_json.cc
  io/study_json.cc
  irregularity/irregularity.cc
  irregularity/sampled_profile.cc
  irregularity/spectra.cc
  params/parameters.cc)
list(TRANSFORM RAILID_FUZZ_LOADER_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/src/railid/)

add_library(railid_fuzz_loaders STATIC ${RAILID_FUZZ_LOADER_SOURCES}
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_targets.cc)
target_include_directories(railid_fuzz_loaders PUBLIC
  ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(railid_fuzz_loaders PUBLIC JSON_DIAGNOSTICS=1
  PRIVATE RAILID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(railid_fuzz_loaders PUBLIC Eigen3::Eigen
  nlohmann_json::nlohmann_json Ceres::ceres NLopt::nlopt_cxx)
target_compile_options(railid_fuzz_loaders PRIVATE
  -fsanitize=fuzzer-no-link,${RAILID_FUZZ_SANITIZERS}
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

set(RAILID_FUZZ_TARGETS params dataset study irregularity fe_support csv)
foreach(target ${RAILID_FUZZ_TARGETS})
  add_executable(${target}_fuzzer fuzzer_main.cc)
  target_compile_definitions(${target}_fuzzer PRIVATE
    RAILID_FUZZ_TARGET="${target}")
  target_link_libraries(${target}_fuzzer PRIVATE railid_fuzz_loaders)
  target_compile_options(${target}_fuzzer PRIVATE
    -fsanitize=fuzzer,${RAILID_FUZZ_SANITIZERS}
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(${target}_fuzzer PRIVATE
    -fsanitize=fuzzer,${RAILID_FUZZ_SANITIZERS})
endforeach()
# tools/fuzz --list reads this.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "${RAILID_FUZZ_TARGETS}\n")
