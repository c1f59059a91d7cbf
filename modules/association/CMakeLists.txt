lidarmesh_module(association DEPENDS lidarmesh_core lidarmesh_raycast TBB::tbb)
