# control: potential fields (high level); later the cascaded low-level controller.
add_library(control potential_field.cpp)
target_link_libraries(control PUBLIC core)
