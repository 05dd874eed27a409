# energy: idealised per-step model, physical rotor power and the battery equivalent circuit on CVODE.
add_library(energy idealised_energy.cpp rotor_power.cpp battery_params.cpp battery_model.cpp
            idealised_energy_params.cpp rotor_power_params.cpp)
target_link_libraries(energy PUBLIC core)
# CVODE stays an implementation detail: no SUNDIALS header is reachable from energy's headers.
target_link_libraries(energy PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial)
# The rotor power model runs every physics step: no errno, so sqrt is one instruction.
target_compile_options(energy PRIVATE -fno-math-errno)
