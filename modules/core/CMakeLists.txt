lidarmesh_module(core DEPENDS yaml-cpp TBB::tbb Threads::Threads SYSTEM_DEPENDS nanoflann::nanoflann)
lidarmesh_fuzz_instrument(lidarmesh_core)
