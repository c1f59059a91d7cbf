# ../puma.yaml with pcl::Poisson (density = input points within two finest cells). On a 30-scan
# simulated city window at depth 10 (lidarmesh bench --benchmark_filter=PoissonWindow) it takes
# 1.1-1.35x the CPU time of Open3D's and, pruned and trimmed the same way, is more accurate:
# 96.1 % of its surface within 5 cm of the world vs 91.4 % (trimmed at 1 m; untrimmed 94.3 vs
# 87.8 %), because its density counts the scan points that support a vertex.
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
  mesher: {type: poisson, backend: pcl, depth: 10, threads: 1, density_radius: 0.0, max_distance: 1.0}
  pruner: {type: density_quantile, quantile: 0.1}
  fuser: {type: mesh_window, every: 30, merge: nearest_view}
