# energy: idealised per-step model and physical rotor power (later: battery on CVODE).
add_library(energy idealised_energy.cpp rotor_power.cpp)
target_link_libraries(energy PUBLIC core)
