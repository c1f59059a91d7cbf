# Frame-to-map ICP: point-to-plane against a voxel point map of the recent scans (the
# "frame-to-map ICP" baseline of PUMA's Table II). Runs without a mesh. The map is a voxel
# hash updated in place and searched where it is (voxel_hash, KISS-ICP's search); it takes
# the 0.25 m registration source, as KISS-ICP inserts its downsampled frame.
# Measured at ef4969b on 2 idle cores (bench odometry, simulated city, HDL-64E): 150 frames,
# 37.3 ms median, 56.6 ms p95 (median of 3 runs), 2.1 mm a frame, 0.064 % drift; 90 frames,
# 29.0 ms median, 2.0 mm, 0.025 %. The 8 real scans of hdl64_clip0-7 (kitti/frame_to_map.yaml):
# 67 ms median. Before (kd-tree rebuilt every frame, convergence 1e-5): 243 ms, 2.6 mm.
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.25, map_points: source}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 100.0}
registration:
  association: {type: voxel_hash, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-4}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 1000, max_jump: 0.4}
map: {type: points, voxel_size: 0.5, max_points_per_voxel: 20, max_range: 100.0}
