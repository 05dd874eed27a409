# app: the firetrack command line.
add_executable(firetrack main.cpp simulate_command.cpp evaluate_command.cpp evolve_command.cpp flight_options.cpp
               reproduce_command.cpp experiment_runs.cpp calibrate_command.cpp)
target_link_libraries(firetrack PRIVATE io optimizer sim core TBB::tbb CLI11::CLI11 nlohmann_json::nlohmann_json)
