# A stage from a plugin that was never built: `lidarmesh run` stops before reading any data,
# naming the plugin, where it looked, and the stages it knows.
plugins: [libhampel_kernel.so]
registration:
  kernel: {type: hampel, scale: 0.5}
map: {type: points, voxel_size: 0.5}
