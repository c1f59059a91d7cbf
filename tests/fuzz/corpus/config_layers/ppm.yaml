preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.0}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
registration:
  association: {type: ray_cast, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-5}
bootstrap: {scans: 5, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 1000, max_jump: 0.4}
map:
  type: ppm
  continuity: 0.1
  match_gate: 0.05
  angular_resolution: 0.0
  max_observations: 0.0
  local_radius: 60.0
  width: 1024
  height: 64
  fov_up: 3.0
  fov_down: -25.0
