# The built-in simulator: procedural worlds, sensor models, trajectories, ground truth.
lidarmesh_module(sim DEPENDS lidarmesh_core lidarmesh_raycast lidarmesh_io TBB::tbb)
