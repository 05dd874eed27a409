# app: the firetrack command line.
add_executable(firetrack main.cpp cli_checks.cpp parallel.cpp sensitivity_command.cpp study.cpp simulate_command.cpp evaluate_command.cpp evolve_command.cpp flight_options.cpp
               reproduce_command.cpp evolution.cpp progress.cpp calibrate_command.cpp replay_command.cpp)
target_link_libraries(firetrack PRIVATE workflow replay report plot output config optimizer sensitivity sim exec core CLI11::CLI11)
