lidarmesh_module(eval DEPENDS lidarmesh_core TBB::tbb)
