# core: plain data shared by all libraries (vectors, params/state structs, RNG, errors).
add_library(core rng.cpp gains.cpp types.cpp param_table.cpp airframe_params.cpp text.cpp sealed_text.cpp)
# Headers are included by folder ("core/...", "sim/..."): from the tree when building, from
# include/firetrack/ of an install (cmake/FiretrackPackage.cmake, docs/cmake.md).
target_include_directories(core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                       $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/firetrack>)
# The headers are C++20: a consumer of the installed package compiles them as such too.
target_compile_features(core PUBLIC cxx_std_20)
target_link_libraries(core PUBLIC Eigen3::Eigen)
