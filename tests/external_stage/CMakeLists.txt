# A registration stage kept in its own project: the Welsch kernel as a plugin, built against
# an installed lidarmesh and loaded by its `lidarmesh` executable. Build and install it with
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<lidarmesh prefix>
#   cmake --build build && cmake --install build --prefix <lidarmesh prefix>
# (or point LIDARMESH_PLUGIN_PATH at build/, or name the library in the YAML's `plugins:`).
cmake_minimum_required(VERSION 3.16)
# C as well as C++: VTK, found through lidarmesh's PCL, needs it for its MPI target.
project(welsch_kernel LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(LIDARMESH_VERSION_WANTED 0.1 CACHE STRING "the lidarmesh version this plugin is written for")
find_package(lidarmesh ${LIDARMESH_VERSION_WANTED} REQUIRED)

# MODULE: a library only ever dlopen()ed. lidarmesh::plugin gives the headers and links no
# lidarmesh library, so the kernel registers into the registry of the executable loading it.
add_library(welsch_kernel MODULE welsch_kernel.cpp)
target_link_libraries(welsch_kernel PRIVATE lidarmesh::plugin)
target_compile_options(welsch_kernel PRIVATE -Wall -Wextra -Werror)
install(TARGETS welsch_kernel LIBRARY DESTINATION lib/lidarmesh/plugins)
