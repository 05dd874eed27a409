# app: the firetrack command line. Parses it into a request, calls one workflow function,
# maps failures to exit codes; includes only workflow/ and core/.
add_executable(firetrack main.cpp cli_checks.cpp commands.cpp)
target_link_libraries(firetrack PRIVATE workflow core CLI11::CLI11)
