find_package(meshoptimizer REQUIRED)
lidarmesh_module(fusion DEPENDS lidarmesh_core TBB::tbb meshoptimizer::meshoptimizer)
