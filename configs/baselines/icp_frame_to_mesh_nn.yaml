# PUMA with nearest-neighbour data association ("NN" in PUMA's Table II): configs/puma.yaml
# with one stage changed - each scan point is paired with the nearest vertex of the local
# mesh and its vertex normal (nearest_neighbor) instead of the first ray-cast hit (ray_cast).
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.0}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
registration:
  association: {type: nearest_neighbor, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-5}
bootstrap: {scans: 30, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 1000, max_jump: 0.4}
map:
  type: mesh
  window: 30            # N: scans in the local map
  min_scans: 30         # the first mesh is of the first N scans, when the bootstrap ends
  remesh_every: 1       # k: re-mesh after every scan, as the reference
  async: false          # true: re-mesh in the background, register on the latest mesh
  voxel: 0.0            # no downsampling of the window before Poisson
  mesher: {type: poisson, backend: open3d, depth: 10, scale: 1.1, linear_fit: false, threads: 1,
           max_distance: 1.0}
  pruner: {type: density_quantile, quantile: 0.1}
  fuser: {type: mesh_window, every: 30, merge: nearest_view, distance: 0.1, normal_angle: 45.0}
