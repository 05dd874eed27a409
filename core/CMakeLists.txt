# core: plain data shared by all libraries (vectors, params/state structs, RNG, errors).
add_library(core rng.cpp gains.cpp types.cpp param_table.cpp airframe_params.cpp text.cpp sealed_text.cpp)
target_include_directories(core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(core PUBLIC Eigen3::Eigen)
