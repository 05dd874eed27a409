# wind: the air the rigid-body UAVs fly through: Dryden turbulence (MIL-F-8785C), discrete
# 1-cosine gusts and shear with height, one stream per UAV (core::WindSource).
add_library(wind wind_params.cpp dryden.cpp wind_field.cpp)
target_link_libraries(wind PUBLIC core)
