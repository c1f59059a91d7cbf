# Embree 3 ray casting against a TriangleMesh (the simulator, the ray_cast association, PPM).
lidarmesh_module(raycast DEPENDS lidarmesh_core ${EMBREE_LIBRARY} TBB::tbb)
