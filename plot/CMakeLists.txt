# plot: every figure (PNG and SVG through cairo, the only cairo user): the canvas, the run
# map, time series, the NSGA-II front and the study figures.
file(GLOB PLOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(plot ${PLOT_SOURCES})
target_link_libraries(plot PUBLIC output sim core PRIVATE PkgConfig::CAIRO)
