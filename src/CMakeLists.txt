# SPDX-License-Identifier: MIT
# railid::core: the model library (parameters -> track, vehicle -> coupled
# system -> spectrum / solutions -> identification / design). Most units use
# only ceres/jet.h (header-only, light) for exact derivatives; the Ceres
# solver and NLopt are included by identification/ and design/ alone, so that
# the other translation units compile quickly.
file(GLOB RAILID_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/railid/*/*.cc)
# distributed/mpi_*.cc, the MPI transport, is a library of its own (below).
list(FILTER RAILID_CORE_SOURCES EXCLUDE REGEX "/distributed/mpi_[^/]*\\.cc$")
add_library(railid_core STATIC ${RAILID_CORE_SOURCES})
add_library(railid::core ALIAS railid_core)
target_include_directories(railid_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(railid_core PUBLIC JSON_DIAGNOSTICS=1)
target_link_libraries(railid_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Ceres::ceres NLopt::nlopt_cxx
  PRIVATE railid_warnings)

# railid::mpi (only with RAILID_WITH_MPI): MpiMap and MpiSession
# (distributed/task_map.h). RAILID_WITH_MPI=1 and MPI's flags reach only what
# links it (the CLI, the distributed tests), not railid_core's objects, so an
# MPI build reuses the default build's compiled library.
if(RAILID_WITH_MPI)
  file(GLOB RAILID_MPI_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/railid/distributed/mpi_*.cc)
  add_library(railid_mpi STATIC ${RAILID_MPI_SOURCES})
  add_library(railid::mpi ALIAS railid_mpi)
  target_compile_definitions(railid_mpi PUBLIC RAILID_WITH_MPI=1)
  target_link_libraries(railid_mpi PUBLIC railid::core MPI::MPI_CXX
    PRIVATE railid_warnings)
endif()
