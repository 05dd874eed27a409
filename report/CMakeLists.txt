# report: markdown reports (reproduce, sensitivity). A report names figures; it does not
# draw them.
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(report ${REPORT_SOURCES})
target_link_libraries(report PUBLIC plot output config sim core)
