lidarmesh_module(fusion DEPENDS lidarmesh_core TBB::tbb)
