lidarmesh_module(normals DEPENDS lidarmesh_core TBB::tbb)
