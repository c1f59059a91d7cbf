lidarmesh_module(registration DEPENDS lidarmesh_core lidarmesh_association TBB::tbb)
