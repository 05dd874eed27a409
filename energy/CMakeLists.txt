# energy: idealised per-step model (later: rotor power, battery on CVODE).
add_library(energy idealised_energy.cpp)
target_link_libraries(energy PUBLIC core)
