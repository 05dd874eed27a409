# The CMake package's test (CTest: cmake_package_consumer; docs/cmake.md): installs the build
# tree into a fresh prefix inside it, configures and builds tests/cmake/consumer against that
# prefix alone, and runs the consumer from a directory without models/ or viewer/. Fails
# when any step fails: the install, find_package(firetrack 0.1 REQUIRED), a package found
# anywhere but the fresh prefix, the build (one source file), or one of the consumer's
# checks. Nothing is downloaded.
#
#   cmake -DFIRETRACK_BINARY_DIR=build -DCONSUMER_SOURCE_DIR=tests/cmake/consumer
#         -DWORK_DIR=build/tests/cmake/consumer-test -DGENERATOR=Ninja
#         [-DMAKE_PROGRAM=...] [-DCXX_COMPILER=...] [-DBUILD_TYPE=Release]
#         -P tests/cmake/run_consumer.cmake

foreach(var IN ITEMS FIRETRACK_BINARY_DIR CONSUMER_SOURCE_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: pass -D${var}=...")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()
set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/build")
set(run_dir "${WORK_DIR}/run")

# Runs one step; on failure prints its output and stops the test.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY "${WORK_DIR}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "run_consumer.cmake: ${what} failed (${status}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

# A fresh prefix and consumer build every time: nothing left from an earlier run is found.
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}" "${run_dir}")

string(TIMESTAMP start "%s")
run_step("cmake --install" "${CMAKE_COMMAND}" --install "${FIRETRACK_BINARY_DIR}" --prefix "${prefix}")
set(config_file "${prefix}/lib/cmake/firetrack/firetrackConfig.cmake")
if(NOT EXISTS "${config_file}")
  message(FATAL_ERROR "run_consumer.cmake: the install wrote no ${config_file}")
endif()

set(configure_args -S "${CONSUMER_SOURCE_DIR}" -B "${consumer_build}" -G "${GENERATOR}"
    "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}" "-DCMAKE_PREFIX_PATH=${prefix}"
    # Only the prefix: no package registry (a user's, or one an export() once wrote).
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(MAKE_PROGRAM)
  list(APPEND configure_args "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}")
endif()
if(CXX_COMPILER)
  list(APPEND configure_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
run_step("configuring the consumer (find_package(firetrack 0.1 REQUIRED))" "${CMAKE_COMMAND}" ${configure_args})
# The package must be the one just installed, not one of /usr/local or the build tree.
file(STRINGS "${consumer_build}/CMakeCache.txt" found_dir REGEX "^firetrack_DIR:")
string(REGEX REPLACE "^firetrack_DIR:[A-Z]+=" "" found_dir "${found_dir}")
file(REAL_PATH "${found_dir}" found_dir)
file(REAL_PATH "${prefix}/lib/cmake/firetrack" expected_dir)
if(NOT found_dir STREQUAL expected_dir)
  message(FATAL_ERROR "run_consumer.cmake: find_package found firetrack in '${found_dir}', not in ${expected_dir}")
endif()

run_step("building the consumer" "${CMAKE_COMMAND}" --build "${consumer_build}" -j 2)
execute_process(COMMAND "${consumer_build}/firetrack_consumer" RESULT_VARIABLE status
                WORKING_DIRECTORY "${run_dir}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "run_consumer.cmake: the consumer's checks failed (${status})")
endif()
string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
message(STATUS "run_consumer.cmake: installed, found, built and ran in ${seconds} s")
