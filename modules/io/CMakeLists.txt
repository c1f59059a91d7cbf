# Scan, trajectory and mesh files. PCL is used only inside io/*.cpp (PCD reading); the public
# io headers do not include it, so modules that include them do not compile PCL.
lidarmesh_module(io DEPENDS lidarmesh_core ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES})
target_include_directories(lidarmesh_io SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
lidarmesh_fuzz_instrument(lidarmesh_io)
