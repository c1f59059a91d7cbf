lidarmesh_module(eval DEPENDS lidarmesh_core lidarmesh_raycast TBB::tbb)
