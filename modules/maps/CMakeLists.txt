find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(meshoptimizer REQUIRED)
lidarmesh_module(maps DEPENDS lidarmesh_core lidarmesh_io lidarmesh_raycast lidarmesh_association lidarmesh_meshing lidarmesh_pruning lidarmesh_fusion Threads::Threads TBB::tbb
  meshoptimizer::meshoptimizer PkgConfig::ZSTD
  SYSTEM_DEPENDS OpenVDB::openvdb)
