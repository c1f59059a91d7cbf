preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.0}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
registration:
  association: {type: point_map, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-5}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 1000, max_jump: 0.4}
map:
  type: surfel
  cell_size: 0.2
  pixel_size: 0.4
  min_radius: 0.05
  max_radius: 1.0
  max_distance: 0.2
  max_angle: 45.0
  p_stable: 0.6
  p_unstable: 0.4
  p_prior: 0.5
  unstable_age: 3
