# The odometry-and-mapping pipeline (a library, so tests drive it directly) and the CLI. The
# library's parts, each a folder, from the bottom up: stages/ (the stage registries and
# plugins), odometry/ (the pipeline, its configuration, one run over a sequence and what it
# writes), evaluation/ (metrics as JSON, map consistency), cluster/ (Slurm), experiment/ (the
# experiment runner: datasets x variants, locally or as a Slurm array; tables, curves, status).
set(pipeline_parts stages odometry evaluation cluster experiment)
set(pipeline_sources)
foreach(part ${pipeline_parts})
  file(GLOB part_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp)
  list(APPEND pipeline_sources ${part_sources})
endforeach()
add_library(lidarmesh_pipeline STATIC ${pipeline_sources})
target_include_directories(lidarmesh_pipeline PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/modules> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/lidarmesh>)
# ${CMAKE_DL_LIBS}: dlopen of stage plugins (plugins.cpp).
target_link_libraries(lidarmesh_pipeline PUBLIC ${LIDARMESH_MODULES} ${CMAKE_DL_LIBS})
target_compile_definitions(lidarmesh_pipeline PRIVATE
  LIDARMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(lidarmesh_pipeline PRIVATE -fno-semantic-interposition)
lidarmesh_warnings(lidarmesh_pipeline)
lidarmesh_fuzz_instrument(lidarmesh_pipeline)

# view/: `lidarmesh view`'s HTTP server (its page is view/web/), a library of its own for the
# CLI and the tests only, so that lidarmesh::pipeline's users need no HTTP library. cpp-httplib
# is Debian's libcpp-httplib-dev: a header and a shared library, found by pkg-config, whose
# flags say which of its options the library was built with.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
file(GLOB view_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp)
add_library(lidarmesh_view STATIC ${view_sources})
target_link_libraries(lidarmesh_view PUBLIC lidarmesh_pipeline PRIVATE PkgConfig::HTTPLIB)
target_compile_definitions(lidarmesh_view PRIVATE
  LIDARMESH_VIEW_WEB_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/view/web")
lidarmesh_warnings(lidarmesh_view)

# The CLI, with the Google Benchmark suite (pipelines/bench/*.cpp) behind `lidarmesh bench`.
find_package(benchmark REQUIRED)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_executable(lidarmesh ${cli_sources})
target_include_directories(lidarmesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(lidarmesh SYSTEM PRIVATE ${CLI11_INCLUDE_DIRS})
target_link_libraries(lidarmesh PRIVATE lidarmesh_pipeline lidarmesh_view CLI11::CLI11
                                        benchmark::benchmark)
# Its symbols are exported (-rdynamic), so that stage plugins it dlopen()s use its registries
# and code instead of carrying copies of their own (see modules/core/plugin.hpp).
set_target_properties(lidarmesh PROPERTIES ENABLE_EXPORTS ON)
lidarmesh_warnings(lidarmesh)
# jemalloc with one arena behind the CLI (cli/allocator.cpp says why): a lower peak RSS than
# glibc's malloc for the same output (modules/maps/README.md, "Compact maps"). The pipeline
# library and the Python module keep the allocator of the program that loads them.
option(LIDARMESH_JEMALLOC "Link the lidarmesh executable with jemalloc (libjemalloc-dev)" ON)
if(LIDARMESH_JEMALLOC)
  find_library(LIDARMESH_JEMALLOC_LIBRARY NAMES jemalloc REQUIRED)
  target_link_libraries(lidarmesh PRIVATE ${LIDARMESH_JEMALLOC_LIBRARY})
  target_compile_definitions(lidarmesh PRIVATE LIDARMESH_JEMALLOC)
endif()

# The git revision, regenerated at every build (see git_revision.cmake).
set(revision_header ${CMAKE_BINARY_DIR}/generated/lidarmesh_git_revision.hpp)
add_custom_target(lidarmesh_git_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${revision_header}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_revision.cmake
  BYPRODUCTS ${revision_header}
  COMMENT "Recording the git revision")
add_dependencies(lidarmesh_pipeline lidarmesh_git_revision)
target_include_directories(lidarmesh_pipeline PRIVATE ${CMAKE_BINARY_DIR}/generated)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(lidarmesh_pipeline PUBLIC nlohmann_json::nlohmann_json)
