# app: the firetrack command line.
add_executable(firetrack main.cpp simulate_command.cpp)
target_link_libraries(firetrack PRIVATE io sim core CLI11::CLI11 nlohmann_json::nlohmann_json)
