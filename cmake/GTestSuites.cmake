# Registers a GoogleTest executable with CTest as one test per test suite (`Suite.*`), not
# one per test: run at build time (tests/CMakeLists.txt, the sanitizer tree), it lists the
# executable's tests and writes CTEST_FILE with an add_test per suite. Under ASan + UBSan each
# process costs about 0.65 s of CPU to start and to check for leaks at exit, which over a
# thousand tests was about 5 minutes of CI; a suite runs its tests in one process.
# Usage: cmake -DTEST_EXECUTABLE=EXE -DCTEST_FILE=FILE -DWORKING_DIRECTORY=DIR -P GTestSuites.cmake
execute_process(COMMAND "${TEST_EXECUTABLE}" --gtest_list_tests
                OUTPUT_VARIABLE listing RESULT_VARIABLE status TIMEOUT 120)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} --gtest_list_tests failed (${status}):\n${listing}")
endif()
string(REPLACE "\n" ";" lines "${listing}")
set(content "# Written by cmake/GTestSuites.cmake from ${TEST_EXECUTABLE} --gtest_list_tests.\n")
set(suites 0)
foreach(line IN LISTS lines)
  # A suite's line starts in column 0 and ends its name with a dot ("Suite." or, for a
  # parameterised suite, "Prefix/Suite."), maybe followed by "  # TypeParam = ..."; its
  # tests' lines are indented.
  if(line MATCHES "^([^ #][^ ]*)\\.( .*)?$")
    set(suite "${CMAKE_MATCH_1}")
    string(APPEND content "add_test([==[${suite}]==] [==[${TEST_EXECUTABLE}]==] [==[--gtest_filter=${suite}.*]==])\n"
                          "set_tests_properties([==[${suite}]==] PROPERTIES WORKING_DIRECTORY [==[${WORKING_DIRECTORY}]==])\n")
    math(EXPR suites "${suites} + 1")
  endif()
endforeach()
if(suites EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} lists no test suite")
endif()
file(WRITE "${CTEST_FILE}" "${content}")
