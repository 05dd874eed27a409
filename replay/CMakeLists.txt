# replay: the replay page (replay.html: the viewer with a run's data) and the reader of a
# run directory that `firetrack replay` turns into one.
file(GLOB REPLAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(replay ${REPLAY_SOURCES})
target_link_libraries(replay PUBLIC output config sim core PRIVATE nlohmann_json::nlohmann_json)
# Embed viewer/ (the replay page: HTML, CSS, JS) so replay.html is written from any directory.
include(${PROJECT_SOURCE_DIR}/cmake/EmbedViewer.cmake)
firetrack_embed_viewer(replay ${PROJECT_SOURCE_DIR}/viewer)
