# ../puma.yaml with the 30-scan window voxel-downsampled to one point per 10 cm before Poisson
# (mean point, mean normal per voxel): fewer points to splat, at the same octree depth.
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.0}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
registration:
  association: {type: ray_cast, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-5}
bootstrap: {scans: 30, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 1000, max_jump: 0.4}
map:
  type: mesh
  window: 30
  min_scans: 30
  remesh_every: 1
  voxel: 0.1
  mesher: {type: poisson, backend: open3d, depth: 10, threads: 1, max_distance: 1.0}
  pruner: {type: density_quantile, quantile: 0.1}
  fuser: {type: mesh_window, every: 30, merge: nearest_view}
