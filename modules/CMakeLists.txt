# Dependency order: each module only uses the ones listed before it. A module is a folder with
# a CMakeLists.txt calling lidarmesh_module(); its name joins LIDARMESH_MODULES, which the
# pipeline links.
set(modules core io raycast sim normals association registration pruning meshing fusion maps eval
    loop_closure)
set(LIDARMESH_MODULES "")
foreach(m ${modules})
  add_subdirectory(${m})
  list(APPEND LIDARMESH_MODULES lidarmesh_${m})
endforeach()
set(LIDARMESH_MODULES ${LIDARMESH_MODULES} PARENT_SCOPE)
