# Frame-to-map ICP, point-to-plane (PUMA's Table II): configs/puma.yaml with the map replaced
# by a voxel point map of the registered scans (KISS-ICP's: 0.5 m voxels, 20 points each,
# cropped 100 m around the sensor) and ray casting by the nearest map point (point_map).
# icp_frame_to_map_p2p.yaml is the point-to-point variant. No bootstrap: the map exists from
# the first scan on.
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.0}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
registration:
  association: {type: point_map, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-5}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 1000, max_jump: 0.4}
map: {type: points, voxel_size: 0.5, max_points_per_voxel: 20, max_range: 100.0}
