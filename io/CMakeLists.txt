# io: the only yaml-cpp user. Config structs <- YAML with range checks; result writers
# (JSON, CSV) and figures (cairo PNG/SVG). Files are globbed so each part can grow alone.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(io ${IO_SOURCES})
target_link_libraries(io PUBLIC optimizer sensitivity sim core PRIVATE yaml-cpp nlohmann_json::nlohmann_json PkgConfig::CAIRO)
# Embed models/**/*.yaml so names such as "train-1" resolve from any directory.
include(${PROJECT_SOURCE_DIR}/cmake/EmbedModels.cmake)
firetrack_embed_models(io ${PROJECT_SOURCE_DIR}/models)
# Embed viewer/ (the replay page: HTML, CSS, JS) so replay.html is written from any directory.
include(${PROJECT_SOURCE_DIR}/cmake/EmbedViewer.cmake)
firetrack_embed_viewer(io ${PROJECT_SOURCE_DIR}/viewer)
