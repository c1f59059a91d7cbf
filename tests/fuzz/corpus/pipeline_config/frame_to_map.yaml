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
