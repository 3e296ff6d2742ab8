# SPDX-License-Identifier: MIT
# One Google Benchmark executable per <unit>_bench.cc (RAILID_BUILD_BENCHMARKS=ON;
# run them all with tools/bench).
file(GLOB RAILID_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(source ${RAILID_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE railid::railid benchmark::benchmark_main railid_warnings)
  target_compile_definitions(${name} PRIVATE RAILID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
