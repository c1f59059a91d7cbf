cmake_minimum_required(VERSION 3.16)
# C is enabled because VTK (pulled in by PCL's CMake config) needs it for its MPI target.
project(lidarmesh VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LIDARMESH_BUILD_TESTS "Build the test suite" ON)
option(LIDARMESH_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(LIDARMESH_BUILD_PYTHON "Build the Python module (pybind11)" ON)
# The clang sanitizer tree of scripts/fuzz.sh and `scripts/test.sh --sanitize address,undefined`
# (scripts/sanitize_tree.sh): tests/fuzz as libFuzzer binaries too (target lidarmesh_fuzz).
option(LIDARMESH_FUZZ "Build tests/fuzz as libFuzzer targets (clang, see scripts/fuzz.sh)" OFF)

# The libraries stay static but are position independent: the Python module links them into
# a shared object, and stage plugins (shared objects) run against the executable's copy.
# -fno-semantic-interposition keeps calls inside our code direct and inlinable, as they are
# in the position-independent executable without -fPIC (nothing interposes our symbols).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)

# Order matters: PCL first, so that VTK's FindTBB defines the TBB targets before TBB's own config.
find_package(PCL 1.12 REQUIRED COMPONENTS common io)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Open3D REQUIRED)
find_package(OpenVDB REQUIRED)
find_package(Threads REQUIRED)
find_package(Ceres 2.1 REQUIRED)  # the loop-closure pose graph (modules/loop_closure)

# Third-party headers are SYSTEM so that -Werror judges our code only.
add_library(lidarmesh_third_party INTERFACE)
target_include_directories(lidarmesh_third_party SYSTEM INTERFACE
  ${EIGEN3_INCLUDE_DIRS} ${YAML_CPP_INCLUDE_DIR} ${EMBREE_INCLUDE_DIRS})

# lidarmesh_module(NAME DEPENDS ...): one static library per folder of modules/, from every .cpp
# in it (recursively), so that adding a stage is adding a file.
function(lidarmesh_module name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;SYSTEM_DEPENDS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(lidarmesh_${name} STATIC ${sources})
  add_library(lidarmesh::${name} ALIAS lidarmesh_${name})
  target_include_directories(lidarmesh_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/modules>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
    $<INSTALL_INTERFACE:include/lidarmesh>)
  target_compile_options(lidarmesh_${name} PRIVATE -fno-semantic-interposition)
  target_link_libraries(lidarmesh_${name} PUBLIC lidarmesh_third_party ${ARG_DEPENDS})
  foreach(dep ${ARG_SYSTEM_DEPENDS})
    get_target_property(dirs ${dep} INTERFACE_INCLUDE_DIRECTORIES)
    if(dirs)
      target_include_directories(lidarmesh_${name} SYSTEM PUBLIC ${dirs})
    endif()
    target_link_libraries(lidarmesh_${name} PUBLIC ${dep})
  endforeach()
  lidarmesh_warnings(lidarmesh_${name})
endfunction()

function(lidarmesh_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

# With LIDARMESH_FUZZ, the libraries that hold the parsers of user files (core, io, pipeline)
# get libFuzzer's coverage instrumentation, so the fuzz targets are guided by their branches;
# the rest of the tree only carries the sanitizers.
function(lidarmesh_fuzz_instrument target)
  if(LIDARMESH_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# core/version.hpp: LIDARMESH_VERSION for the code, the CLI's --version and run.json.
configure_file(modules/core/version.hpp.in ${PROJECT_BINARY_DIR}/generated/core/version.hpp
  @ONLY)

add_subdirectory(modules)
add_subdirectory(pipelines)
if(LIDARMESH_BUILD_PYTHON)
  # Built into build/python, so that PYTHONPATH=build/python imports it.
  add_subdirectory(pipelines/python ${PROJECT_BINARY_DIR}/python)
endif()
include(pipelines/install/install.cmake)

if(LIDARMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)  # with tests/fuzz, replaying its corpus and regressions
elseif(LIDARMESH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
