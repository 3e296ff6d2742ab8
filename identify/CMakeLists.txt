# SPDX-License-Identifier: MIT
# The `identify` command line: argument parsing only, all work in the library
# (railid::workflows and the layers below it).
file(GLOB RAILID_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(identify ${RAILID_CLI_SOURCES})
target_link_libraries(identify PRIVATE railid::workflows CLI11::CLI11 railid_warnings)
if(RAILID_WITH_MPI)
  target_link_libraries(identify PRIVATE railid::mpi)  # identify batch --mpi
endif()
# `identify fit --plot` runs tools/plot_fit.py from the source tree.
target_compile_definitions(identify PRIVATE RAILID_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
# Argument parsing only: optimising CLI11's templates buys nothing.
target_compile_options(identify PRIVATE -O1)
# identify --version: the commit at configure time ("unknown" outside a git
# checkout), the project's and NLopt's versions (NLopt has no version
# macros). Only version.cc sees them, so a new commit recompiles one file.
set(RAILID_GIT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
    OUTPUT_VARIABLE commit RESULT_VARIABLE commit_result
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(commit_result EQUAL 0 AND commit)
    set(RAILID_GIT_COMMIT ${commit})
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} status --porcelain --untracked-files=no
      OUTPUT_VARIABLE dirty ERROR_QUIET)
    if(dirty)
      string(APPEND RAILID_GIT_COMMIT "-dirty")
    endif()
  endif()
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/version.cc PROPERTIES
  COMPILE_DEFINITIONS "RAILID_VERSION=\"${PROJECT_VERSION}\";RAILID_GIT_COMMIT=\"${RAILID_GIT_COMMIT}\";RAILID_NLOPT_VERSION=\"${NLopt_VERSION}\"")
# Unity units of eight (RAILID_UNITY_BUILD): CLI11's and json's templates
# are instantiated once per unit, not once per command. Each command's
# helpers therefore have names of their own (RunFit, FitCommandOptions).
set_target_properties(identify PROPERTIES
  UNITY_BUILD ${RAILID_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)
