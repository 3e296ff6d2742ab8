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
