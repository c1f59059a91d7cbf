# Frame-to-frame ICP, the weakest odometry baseline of PUMA's Table II: configs/puma.yaml with
# two stages changed - the map is the previous scan only (last_scan) and the association the
# nearest point of it (point_map) instead of ray casting on a mesh. Everything else (range,
# normals, point-to-plane metric, Huber kernel, solver, tracking) is PUMA's. No bootstrap:
# the map exists from the first scan on.
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.0}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
registration:
  association: {type: point_map, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-5}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 1000, max_jump: 0.4}
map: {type: last_scan, voxel_size: 0.0}
