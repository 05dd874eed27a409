# control: potential fields (high level); the cascaded velocity/attitude/rate controller,
# the motor mixer and the fleet's core::FlightController (low level).
add_library(control potential_field.cpp motor_mixer.cpp cascade_controller.cpp fleet_controller.cpp
            velocity_smoothing.cpp
            cascade_params.cpp potential_field_params.cpp)
target_link_libraries(control PUBLIC core)
# The hot loop (every physics step) calls sqrt: without errno it is one instruction.
target_compile_options(control PRIVATE -fno-math-errno)
