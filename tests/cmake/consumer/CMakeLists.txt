# A project outside the tree that uses firetrack's installed CMake package, as docs/cmake.md
# tells a user to; configured, built and run by tests/cmake/run_consumer.cmake against an
# install into the build directory. REQUIRED: a package that is not found fails the test.
cmake_minimum_required(VERSION 3.25)
project(firetrack_consumer LANGUAGES CXX)

find_package(firetrack 0.1 REQUIRED)
message(STATUS "firetrack_consumer: firetrack ${firetrack_VERSION} from ${firetrack_DIR}")

add_executable(firetrack_consumer main.cpp)
# workflow too, though main.cpp calls nothing of it: its link interface
# names every dependency (cairo and Bullet through pkg-config, yaml-cpp, SUNDIALS, TBB,
# pagmo, MPI), so that each must resolve from firetrackConfig.cmake.
target_link_libraries(firetrack_consumer PRIVATE firetrack::sim firetrack::config firetrack::output
                      firetrack::workflow)
target_compile_options(firetrack_consumer PRIVATE -Wall -Wextra -Wpedantic)
