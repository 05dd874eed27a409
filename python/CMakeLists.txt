# python: `import firetrack` (docs/python.md), a front end like app/: the pybind11 extension
# _firetrack (bindings/, over workflow/ and env/) and the package around it (firetrack/),
# assembled in the build tree's python/firetrack so that `PYTHONPATH=build/python` imports it,
# and installed into the prefix's site-packages.
# The interpreter and pybind11 are found in the top-level CMakeLists.txt (the tests use it too).

# NO_EXTRAS: no LTO (the libraries are not LTO objects, and GCC 12 warns falsely under it).
pybind11_add_module(_firetrack MODULE NO_EXTRAS
  bindings/module.cpp bindings/common.cpp bindings/runs.cpp bindings/env.cpp bindings/studies.cpp)
target_include_directories(_firetrack PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(_firetrack PRIVATE workflow env)
set(FIRETRACK_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/firetrack)
set_target_properties(_firetrack PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FIRETRACK_PYTHON_DIR})

# The package's Python files, copied beside the extension at build time.
file(GLOB FIRETRACK_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/firetrack/*.py)
set(FIRETRACK_PY_OUTPUTS)
foreach(source ${FIRETRACK_PY_SOURCES})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${FIRETRACK_PYTHON_DIR}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${FIRETRACK_PYTHON_DIR}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND FIRETRACK_PY_OUTPUTS ${FIRETRACK_PYTHON_DIR}/${name})
endforeach()
add_custom_target(firetrack_python_package ALL DEPENDS ${FIRETRACK_PY_OUTPUTS})
add_dependencies(_firetrack firetrack_python_package)

# site-packages of the prefix: lib/python3.X/site-packages (Debian's python3 reads
# /usr/local/lib/python3.X/dist-packages; docs/python.md says how to point PYTHONPATH).
set(FIRETRACK_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the firetrack package, relative to the prefix")
install(TARGETS _firetrack LIBRARY DESTINATION ${FIRETRACK_PYTHON_INSTALL_DIR}/firetrack COMPONENT python)
install(FILES ${FIRETRACK_PY_SOURCES} DESTINATION ${FIRETRACK_PYTHON_INSTALL_DIR}/firetrack COMPONENT python)
