preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.5}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
registration:
  association: {type: ray_cast, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 15, convergence: 1.0e-3}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 500, max_jump: 0.4}
map:
  type: tsdf_blocks
  voxel_size: 0.1
  truncation: 3.0
  weighting: constant
  min_cosine: 0.3
  min_weight: 0.5
  fill_holes: 1
  integration_voxel: 0.1
  max_range: 70.0
  remesh_tolerance: 0.03
  scene_chunk: 4
  target_range: 50.0
  threads: 0
  async: false
  hit_normals: interpolated
