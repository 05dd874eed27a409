# One GoogleTest executable; sources mirror the tree (tests/fire/boundary_test.cpp, ...).
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(firetrack_tests ${TEST_SOURCES})
# The tests' own code is thin (assertions, small oracles); what they test is the libraries,
# built at the tree's optimisation. So the test sources build at -O0: under ASan + UBSan at
# -O2 they compiled three times as slowly (a test file 26 s against 8 s), the largest part of
# CI's time, and at -O3 twice as slowly (8 s against 4 s). (-O1 is no middle way: GCC 12's
# -Warray-bounds then misfires on std::string copies in them.) A later -O wins over the
# configuration's.
target_compile_options(firetrack_tests PRIVATE -O0)
# The headers nearly every test file parses, precompiled once per tree: about 0.8 s of the
# 2 to 8 s each test file takes to compile (measured on tests/app/cli_test.cpp,
# config/config_reader_test.cpp, fire/surface_fire_test.cpp, sim/reproduction_test.cpp). Only
# third-party and standard headers, so that a change to the project's rebuilds no more.
target_precompile_headers(firetrack_tests PRIVATE
  <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry>
  <algorithm> <cmath> <filesystem> <fstream> <functional> <map> <memory> <optional> <sstream> <string> <vector>)
target_link_libraries(firetrack_tests PRIVATE workflow env replay report plot output config optimizer sensitivity sim exec control dynamics energy landscape fire core
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(firetrack_tests PRIVATE
  FIRETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FIRETRACK_BINARY="$<TARGET_FILE:firetrack>")
# CTest runs each test in a process of its own; in the sanitizer tree each test suite instead
# (cmake/GTestSuites.cmake: a sanitised process costs 0.65 s of CPU to start and end).
if(FIRETRACK_SANITIZE)
  set(FIRETRACK_SUITES_FILE ${CMAKE_CURRENT_BINARY_DIR}/firetrack_tests_suites.cmake)
  add_custom_command(TARGET firetrack_tests POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DTEST_EXECUTABLE=$<TARGET_FILE:firetrack_tests> -DCTEST_FILE=${FIRETRACK_SUITES_FILE}
            -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/GTestSuites.cmake
    BYPRODUCTS ${FIRETRACK_SUITES_FILE}
    VERBATIM)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/firetrack_tests_include.cmake
       "if(EXISTS \"${FIRETRACK_SUITES_FILE}\")\n  include(\"${FIRETRACK_SUITES_FILE}\")\nelse()\n"
       "  add_test(firetrack_tests_NOT_BUILT firetrack_tests_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/firetrack_tests_include.cmake)
else()
  include(GoogleTest)
  gtest_discover_tests(firetrack_tests DISCOVERY_TIMEOUT 60)
endif()
# The CLI tests run the executable.
add_dependencies(firetrack_tests firetrack)
target_link_libraries(firetrack_tests PRIVATE nlohmann_json::nlohmann_json)
# tests/plot/plot_canvas_test.cpp includes plot/plot_canvas.hpp, which includes <cairo.h>.
target_link_libraries(firetrack_tests PRIVATE PkgConfig::CAIRO)
# The MPI tests (tests/app/mpi_cli_test.cpp) launch the executable with mpirun.
if(FIRETRACK_HAVE_MPI)
  target_compile_definitions(firetrack_tests PRIVATE FIRETRACK_HAVE_MPI FIRETRACK_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
# Every docs/ path and docs/design.md section a source or docs file cites exists
# (scripts/check_doc_citations.py).
add_test(NAME doc_citations COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_doc_citations.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The replay page in a real browser (tests/browser): headless Chromium (scripts/setup.sh
# installs it). Without it the test fails and says so, rather than vanishing. Not in the
# sanitizer tree: it tests the page, not C++.
if(NOT FIRETRACK_SANITIZE)
  find_program(FIRETRACK_CHROMIUM chromium)
  if(FIRETRACK_CHROMIUM)
    add_test(NAME replay_browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/run.sh $<TARGET_FILE:firetrack>)
  else()
    add_test(NAME replay_browser COMMAND sh -c "echo 'chromium is not installed (scripts/setup.sh installs it)'; exit 1")
  endif()
  set_tests_properties(replay_browser PROPERTIES TIMEOUT 300)
endif()
# The Python module (python/, docs/python.md) under pytest, one test per file so that a file
# whose tests vanished fails (pytest exits 5 when it collects none; CTest fails any non-zero
# exit). Not in the sanitizer tree: the module loads into an interpreter built without ASan.
if(FIRETRACK_PYTHON AND NOT FIRETRACK_SANITIZE)
  file(GLOB PYTHON_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${PYTHON_TEST_FILES})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python_${test_name} PROPERTIES TIMEOUT 900
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FIRETRACK_BINARY=$<TARGET_FILE:firetrack>;FIRETRACK_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
# The CMake package (docs/cmake.md): `cmake --install` of this tree into a prefix inside it,
# then a consumer project (tests/cmake/consumer) configured with find_package(firetrack),
# built and run against it (tests/cmake/run_consumer.cmake). About 5 s, most of it configuring
# a fresh project and compiling the consumer's one file. Not in the sanitizer tree: its
# archives need -fsanitize on the consumer's link line too, which an installed package does
# not carry, and CI's time there is tight; the install rules are the same in both trees.
if(NOT FIRETRACK_SANITIZE)
  add_test(NAME cmake_package_consumer
           COMMAND ${CMAKE_COMMAND} -DFIRETRACK_BINARY_DIR=${CMAKE_BINARY_DIR}
                   -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cmake/consumer
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake/consumer-test
                   -DGENERATOR=${CMAKE_GENERATOR} -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_consumer.cmake)
  set_tests_properties(cmake_package_consumer PROPERTIES TIMEOUT 300)
endif()
