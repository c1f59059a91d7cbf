# The Python module `lidarmesh` (pybind11, for Debian's /usr/bin/python3): the package
# lidarmesh/ with the extension _lidarmesh, assembled in build/python so that
# PYTHONPATH=build/python works without installing.
# Debian's interpreter (with python3-numpy), not whichever python3 comes first on PATH.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no LTO or stripping, so the module is built like the CLI from the same objects.
pybind11_add_module(lidarmesh_python MODULE NO_EXTRAS ${python_sources})
set_target_properties(lidarmesh_python PROPERTIES
  OUTPUT_NAME _lidarmesh
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lidarmesh)
target_link_libraries(lidarmesh_python PRIVATE lidarmesh_pipeline)
lidarmesh_warnings(lidarmesh_python)

set(python_package ${CMAKE_CURRENT_BINARY_DIR}/lidarmesh)
add_custom_command(TARGET lidarmesh_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different
          ${CMAKE_CURRENT_SOURCE_DIR}/lidarmesh/__init__.py ${python_package}/__init__.py)

# Installed beside Debian's own modules' layout: PREFIX/lib/python3/dist-packages/lidarmesh.
set(LIDARMESH_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS lidarmesh_python LIBRARY DESTINATION ${LIDARMESH_PYTHON_INSTALL_DIR}/lidarmesh)
install(FILES lidarmesh/__init__.py DESTINATION ${LIDARMESH_PYTHON_INSTALL_DIR}/lidarmesh)
