# `cmake --install build --prefix P`: the libraries, the headers (P/include/lidarmesh, laid
# out as modules/ and pipelines/ are, so includes read "core/se3.hpp" as in the tree), the
# executable, and P/lib/cmake/lidarmesh with the exported targets lidarmesh::<module>.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Relative to the prefix, and fixed (not GNUInstallDirs' multiarch libdir), so that a plugin
# project installs to the same place: the executable, PREFIX/bin/lidarmesh, looks there.
set(LIDARMESH_PLUGIN_INSTALL_DIR lib/lidarmesh/plugins)
target_compile_definitions(lidarmesh PRIVATE
  LIDARMESH_PLUGIN_INSTALL_DIR="${LIDARMESH_PLUGIN_INSTALL_DIR}")

# Stage plugins compile against the headers and link no lidarmesh library: the stages they add
# must go into the registries of the executable that loads them (see core/plugin.hpp).
add_library(lidarmesh_plugin INTERFACE)
target_include_directories(lidarmesh_plugin INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/modules>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lidarmesh>)
target_link_libraries(lidarmesh_plugin INTERFACE lidarmesh_third_party)
set_target_properties(lidarmesh_plugin PROPERTIES EXPORT_NAME plugin)
add_library(lidarmesh::plugin ALIAS lidarmesh_plugin)

set(exported lidarmesh_third_party lidarmesh_plugin lidarmesh_pipeline lidarmesh)
foreach(m ${LIDARMESH_MODULES})
  string(REPLACE "lidarmesh_" "" short ${m})
  set_target_properties(${m} PROPERTIES EXPORT_NAME ${short})
  list(APPEND exported ${m})
endforeach()
set_target_properties(lidarmesh_third_party PROPERTIES EXPORT_NAME third_party)
set_target_properties(lidarmesh_pipeline PROPERTIES EXPORT_NAME pipeline)

install(TARGETS ${exported} EXPORT lidarmeshTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lidarmesh)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/modules/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lidarmesh
  FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/pipelines/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lidarmesh/pipelines
  FILES_MATCHING PATTERN "*.hpp" PATTERN cli EXCLUDE PATTERN bench EXCLUDE PATTERN python EXCLUDE
  PATTERN install EXCLUDE PATTERN view EXCLUDE)
# `lidarmesh view`'s page and the three.js it imports (from node_modules, put there by
# scripts/install_deps.sh), laid out as in the source tree: PREFIX/bin/lidarmesh finds them in
# PREFIX/share/lidarmesh/view (pipelines/view/view_server.cpp, findWebFolder).
set(view_web ${PROJECT_SOURCE_DIR}/pipelines/view/web)
install(FILES ${view_web}/index.html DESTINATION ${CMAKE_INSTALL_DATADIR}/lidarmesh/view)
install(DIRECTORY ${view_web}/js DESTINATION ${CMAKE_INSTALL_DATADIR}/lidarmesh/view)
if(EXISTS ${view_web}/node_modules/three/build/three.module.js)
  install(FILES ${view_web}/node_modules/three/build/three.module.js
    DESTINATION ${CMAKE_INSTALL_DATADIR}/lidarmesh/view/node_modules/three/build)
  install(FILES ${view_web}/node_modules/three/LICENSE
    DESTINATION ${CMAKE_INSTALL_DATADIR}/lidarmesh/view/node_modules/three)
  install(DIRECTORY ${view_web}/node_modules/three/examples/jsm/controls
    DESTINATION ${CMAKE_INSTALL_DATADIR}/lidarmesh/view/node_modules/three/examples/jsm)
else()
  message(WARNING "three.js is not in ${view_web}/node_modules (run scripts/install_deps.sh): "
                  "`cmake --install` leaves it out and the installed `lidarmesh view` refuses to start")
endif()
install(FILES ${PROJECT_BINARY_DIR}/generated/core/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lidarmesh/core)
install(DIRECTORY DESTINATION ${LIDARMESH_PLUGIN_INSTALL_DIR})

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/lidarmesh)
install(EXPORT lidarmeshTargets NAMESPACE lidarmesh:: DESTINATION ${config_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/pipelines/install/lidarmeshConfig.cmake.in
  ${PROJECT_BINARY_DIR}/lidarmeshConfig.cmake
  INSTALL_DESTINATION ${config_dir}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
# Before 1.0 a minor version may change the stage interfaces: only the same major.minor fits.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lidarmeshConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lidarmeshConfig.cmake
              ${PROJECT_BINARY_DIR}/lidarmeshConfigVersion.cmake
  DESTINATION ${config_dir})
