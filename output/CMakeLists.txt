# output: what a run leaves on disk. Atomic files, staged output directories, the signal
# path that cleans them, output-path checks, CSV and JSON writers (metrics.json, studies,
# evaluation, evolution, calibration) and the checkpoint store. No figures.
file(GLOB OUTPUT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(output ${OUTPUT_SOURCES})
target_link_libraries(output PUBLIC config optimizer sensitivity sim wind core PRIVATE nlohmann_json::nlohmann_json)
