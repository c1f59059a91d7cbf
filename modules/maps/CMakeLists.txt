lidarmesh_module(maps DEPENDS lidarmesh_core lidarmesh_io lidarmesh_raycast lidarmesh_association lidarmesh_meshing lidarmesh_pruning lidarmesh_fusion Threads::Threads TBB::tbb
  SYSTEM_DEPENDS OpenVDB::openvdb)
