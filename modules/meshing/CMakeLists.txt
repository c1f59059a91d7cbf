# Surface reconstruction: Poisson (Open3D or PCL backend) and the PPM online mesh.
find_package(PCL 1.12 REQUIRED COMPONENTS common surface search kdtree)
lidarmesh_module(meshing
  DEPENDS lidarmesh_core lidarmesh_raycast TBB::tbb
          ${PCL_SURFACE_LIBRARIES} ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_COMMON_LIBRARIES}
  SYSTEM_DEPENDS Open3D::Open3D)
target_include_directories(lidarmesh_meshing SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
# PoissonRecon's solver is instantiated in detail/poisson_pcl.cpp; its loops are OpenMP's, as
# in libpcl_surface (without it, `threads` would split the work but run it on one core).
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(lidarmesh_meshing PRIVATE OpenMP::OpenMP_CXX)
