# SPDX-License-Identifier: MIT
# The installable package: the layer libraries, their headers under
# include/railid, the identify program, and lib/cmake/railid with
# railidConfig.cmake, so that find_package(railid CONFIG) finds an installed
# railid (examples/frf_and_fit builds against one in the ctest test
# examples.InstalledPackage).
include(CMakePackageConfigHelpers)

set(RAILID_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/railid)
set(RAILID_EXPORTED_TARGETS ${RAILID_LAYERS} railid_jet railid_railid)
if(RAILID_WITH_MPI)
  list(APPEND RAILID_EXPORTED_TARGETS railid_mpi)
endif()
# (The layers name include/ themselves, $<INSTALL_INTERFACE> in src/.)
install(TARGETS ${RAILID_EXPORTED_TARGETS} EXPORT railidTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS identify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The public headers. Not: design/nlopt_algorithm.h, the NLopt side of
# design/ (it includes nlopt.hpp, which consumers do not get), and
# identification/record_residual_jet.h, the Jet kernel's definition for the
# files that instantiate it, and identification/fit_stages.h, the stages of
# Fit() on a ceres::Problem.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/railid
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h"
  PATTERN "nlopt_algorithm.h" EXCLUDE
  PATTERN "record_residual_jet.h" EXCLUDE
  PATTERN "fit_stages.h" EXCLUDE)
install(EXPORT railidTargets NAMESPACE railid::
  DESTINATION ${RAILID_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/railidConfig.cmake.in
  ${PROJECT_BINARY_DIR}/railidConfig.cmake
  INSTALL_DESTINATION ${RAILID_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/railidConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/railidConfig.cmake
  ${PROJECT_BINARY_DIR}/railidConfigVersion.cmake
  DESTINATION ${RAILID_INSTALL_CMAKEDIR})
