# workflow: one function per command, each taking a resolved request and a progress sink,
# and the output sets that combine data files, figures, reports and replay pages.
file(GLOB WORKFLOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(workflow ${WORKFLOW_SOURCES})
target_link_libraries(workflow PUBLIC replay report plot output config optimizer sensitivity sim wind exec core)
