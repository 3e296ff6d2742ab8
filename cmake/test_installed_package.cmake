# SPDX-License-Identifier: MIT
# ctest examples.InstalledPackage: installs the build into a temporary
# prefix and builds examples/frf_and_fit against it as an outside project
# (find_package(railid CONFIG)), with the build's generator, compiler, build
# type and compiler launcher, then runs it.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DGENERATOR=...
#         -DCXX_COMPILER=... -DBUILD_TYPE=... [-DLAUNCHER=...]
#         -P test_installed_package.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER BUILD_TYPE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "test_installed_package.cmake needs -D${var}=")
  endif()
endforeach()

# run(<step> <command>...): runs the command, fails the test with its output.
function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code
    OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${step} failed (${code}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

# A folder of its own, emptied first: a stale install or example build must
# not hide a missing file.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(example_build ${WORK_DIR}/build)
run(install ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(private design/nlopt_algorithm.h identification/record_residual_jet.h
    identification/fit_stages.h)
  if(EXISTS ${prefix}/include/railid/${private})
    message(FATAL_ERROR "the private header ${private} was installed")
  endif()
endforeach()

set(configure_args -S ${SOURCE_DIR}/examples/frf_and_fit -B ${example_build}
  -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix}
  -DRAILID_EXAMPLE_DATA_DIR=${SOURCE_DIR}/datasets)
if(LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run(configure ${CMAKE_COMMAND} ${configure_args})
# The package, not railid's source tree, must have been found.
file(STRINGS ${example_build}/CMakeCache.txt railid_dir REGEX "^railid_DIR:")
if(NOT railid_dir MATCHES "${prefix}/")
  message(FATAL_ERROR "find_package(railid) found ${railid_dir}, not ${prefix}")
endif()
run(build ${CMAKE_COMMAND} --build ${example_build})
run(example ${example_build}/frf_and_fit)
message("${output}")
foreach(expected "FRF, manchester_ballasted" "f =   20 Hz:" "fit: CONVERGENCE"
                 "  s   = " "  kH  = ")
  string(FIND "${output}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the example's output lacks \"${expected}\"")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
