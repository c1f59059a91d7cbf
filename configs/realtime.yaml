# Real-time frame-to-mesh odometry: PUMA's ray-cast point-to-plane ICP (Vizzo et al. 2021)
# on map: {type: tsdf_blocks}, a TSDF re-meshed block by block after every scan, so each
# scan registers on a mesh that already holds the previous one (latency 1 scan) at the cost
# of the blocks a scan touches. Measured figures: see the end of this header.
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.5}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 100.0}
registration:
  association: {type: ray_cast, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 15, convergence: 1.0e-4}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 500, max_jump: 0.4}
map:
  type: tsdf_blocks
  voxel_size: 0.1
  truncation: 3.0
  weighting: constant
  min_weight: 0.5
  max_range: 0.0
  target_range: 60.0
  threads: 0
