base: b.yaml
map:
  remesh_every: 5
  async: true
  mesher: {threads: 1}
%%
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.0}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0,
          vertex_map: registration}
registration:
  association: {type: ray_cast, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-5}
bootstrap: {scans: 30, association: {type: point_map, max_distance: 1.0},
            map: {type: points, voxel_size: 0.5, max_points_per_voxel: 20, max_range: 100.0}}
tracking: {min_correspondences: 1000, max_jump: 0.4}
map:
  type: mesh
  window: 30
  min_scans: 30
  remesh_every: 1
  async: false
  voxel: 0.1
  mesher: {type: poisson, backend: pcl, density: support, density_radius: 0.0, depth: 10,
           scale: 1.1, threads: 0, max_distance: 1.0}
  pruner: {type: density_quantile, quantile: 0.1}
  fuser: {type: mesh_window, every: 30, merge: nearest_view, distance: 0.1, normal_angle: 45.0}
