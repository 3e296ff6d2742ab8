# SPDX-License-Identifier: MIT
# One static library per layer of docs/architecture.md, lowest first; each
# links the layer below it PUBLIC and its own third-party libraries only:
#   railid::core       core/                                Eigen, Threads
#   railid::numerics   numerics/
#   railid::model      params irregularity track vehicle data coupled
#   railid::engines    spectrum response fe
#   railid::inference  identification design               Ceres, NLopt PRIVATE
#   railid::io         io/                                  nlohmann_json PUBLIC
#   railid::workflows  distributed (not mpi_*.cc) workflows
#   railid::mpi        distributed/mpi_*.cc (RAILID_WITH_MPI only)
#   railid::railid     all of them (INTERFACE), header railid/railid.h
# Most units use only ceres/jet.h (header-only) for exact derivatives; the
# Ceres solver and NLopt are compiled into inference alone, so that the other
# translation units compile quickly and a consumer links them only through
# inference's static library.

# ceres/jet.h for the public headers that name ceres::Jet
# (identification/model_transfer.h): Ceres's include directories without its
# solver library (jet.h includes Eigen and Ceres's own headers, nothing of
# glog or gflags). The generator expression is exported as it is, so that an
# installed railid takes the include directories of the consumer's Ceres.
add_library(railid_jet INTERFACE)
add_library(railid::jet ALIAS railid_jet)
set_target_properties(railid_jet PROPERTIES EXPORT_NAME jet)
target_include_directories(railid_jet INTERFACE
  $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(railid_jet INTERFACE Eigen3::Eigen)

set(RAILID_LAYERS)
# railid_add_layer(<layer> <module>...): railid_<layer> from the *.cc of
# src/railid/<module>/, alias railid::<layer>.
function(railid_add_layer layer)
  set(sources)
  foreach(module ${ARGN})
    file(GLOB module_sources CONFIGURE_DEPENDS
      ${CMAKE_CURRENT_SOURCE_DIR}/railid/${module}/*.cc)
    list(APPEND sources ${module_sources})
  endforeach()
  # distributed/mpi_*.cc, the MPI transport, is railid::mpi (below).
  list(FILTER sources EXCLUDE REGEX "/distributed/mpi_[^/]*\\.cc$")
  add_library(railid_${layer} STATIC ${sources})
  add_library(railid::${layer} ALIAS railid_${layer})
  set_target_properties(railid_${layer} PROPERTIES EXPORT_NAME ${layer})
  target_include_directories(railid_${layer} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(railid_${layer} PRIVATE $<BUILD_INTERFACE:railid_warnings>)
  set(RAILID_LAYERS ${RAILID_LAYERS} railid_${layer} PARENT_SCOPE)
endfunction()

# railid_unity_layer(<target>): with RAILID_UNITY_BUILD, compile the layer's
# files in unity units of eight: json's, Ceres's and Eigen's templates are
# parsed and instantiated once per unit instead of once per file, for a
# fraction of the CPU (docs/performance.md). Helpers in the anonymous
# namespaces of one layer's files must therefore have distinct names.
function(railid_unity_layer target)
  set_target_properties(${target} PROPERTIES
    UNITY_BUILD ${RAILID_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)
endfunction()

railid_add_layer(core core)
target_link_libraries(railid_core PUBLIC Eigen3::Eigen Threads::Threads)

railid_add_layer(numerics numerics)
target_link_libraries(railid_numerics PUBLIC railid_core)

railid_add_layer(model params irregularity track vehicle data coupled)
target_link_libraries(railid_model PUBLIC railid_numerics PRIVATE railid_jet)

railid_add_layer(engines spectrum response fe)
target_link_libraries(railid_engines PUBLIC railid_model)

railid_add_layer(inference identification design)
target_link_libraries(railid_inference PUBLIC railid_engines railid_jet
  PRIVATE Ceres::ceres NLopt::nlopt_cxx)
railid_unity_layer(railid_inference)
# The record residual's Jet kernels stay units of their own: each is one of
# the build's longest steps and needs most of its memory (docs/performance.md).
set_source_files_properties(
  ${CMAKE_CURRENT_SOURCE_DIR}/railid/identification/record_residual_jet_narrow.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/railid/identification/record_residual_jet_wide.cc
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# JSON_DIAGNOSTICS changes nlohmann's messages (they name the JSON pointer)
# and its layout: every unit that sees json must see it, hence PUBLIC.
railid_add_layer(io io)
railid_unity_layer(railid_io)
# Combined with any other io unit, GCC 12 at -O3 reports a false
# -Warray-bounds inside nlohmann::json's own set_parents() (JSON_DIAGNOSTICS);
# alone it does not, and it is one of io's longest units anyway.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/railid/io/study_json.cc
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_compile_definitions(railid_io PUBLIC JSON_DIAGNOSTICS=1)
target_link_libraries(railid_io PUBLIC railid_inference nlohmann_json::nlohmann_json)

railid_add_layer(workflows distributed workflows)
target_link_libraries(railid_workflows PUBLIC railid_io)
railid_unity_layer(railid_workflows)

add_library(railid_railid INTERFACE)
add_library(railid::railid ALIAS railid_railid)
set_target_properties(railid_railid PROPERTIES EXPORT_NAME railid)
target_link_libraries(railid_railid INTERFACE ${RAILID_LAYERS})

# railid::mpi (only with RAILID_WITH_MPI): MpiMap and MpiSession
# (distributed/task_map.h). RAILID_WITH_MPI=1 and MPI's flags reach only what
# links it (the CLI, the distributed tests), not the layers' objects, so an
# MPI build reuses the default build's compiled library.
if(RAILID_WITH_MPI)
  file(GLOB RAILID_MPI_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/railid/distributed/mpi_*.cc)
  add_library(railid_mpi STATIC ${RAILID_MPI_SOURCES})
  add_library(railid::mpi ALIAS railid_mpi)
  set_target_properties(railid_mpi PROPERTIES EXPORT_NAME mpi)
  target_compile_definitions(railid_mpi PUBLIC RAILID_WITH_MPI=1)
  target_link_libraries(railid_mpi PUBLIC railid_workflows MPI::MPI_CXX
    PRIVATE $<BUILD_INTERFACE:railid_warnings>)
endif()
# cmake/install.cmake exports them.
set(RAILID_LAYERS ${RAILID_LAYERS} PARENT_SCOPE)
