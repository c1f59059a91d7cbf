lidarmesh_module(fusion DEPENDS lidarmesh_core)
