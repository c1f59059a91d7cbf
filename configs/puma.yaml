# PUMA: frame-to-mesh LiDAR odometry on Poisson meshes (Vizzo et al., ICRA 2021), with every
# parameter of the paper and its public reference code:
#   range-image normals (1024 x 64 pixels, 50 m), ray-cast association, point-to-plane + Huber
#   (0.5 m), 30 ICP iterations; a bootstrap for the first N = 30 scans; a local map of the last
#   N = 30 scans meshed after every scan by Poisson at depth 10, the lowest 10 % of densities
#   pruned; every M = 30 scans the local mesh joins the global mesh.
# Where the reference has known weaknesses, lidarmesh departs from it (each departure is one
# ablation; configs/ablations/puma_reference.yaml undoes them all). Measured on the 90-frame
# simulated city (seed 1), own poses, F@10cm against the ground truth seen from within 50 m
# (simulate --gt-range 50): this file 94.75 % (accuracy 3.6 cm), the reference 79.6 % (6.3 cm,
# re-meshed every 10 scans); modules/maps/README.md, "Mesh maps", has each ablation.
#   - normals.vertex_map: registration registers the range image's vertex map (one point per
#     pixel, as the reference: 2.3x fewer rays) but meshes every point within 50 m (the
#     reference meshes the vertex map: ablations/mesh_vertex_map.yaml);
#   - bootstrap.map: points registers the first scans against a voxel map of the recent scans
#     (the reference registers to the previous scan, whose rotation error, 0.1-0.3 deg at scan
#     30, every later pose and the mesh keep: ablations/bootstrap_frame_to_frame.yaml);
#   - mesher: pcl::Poisson pruned on the count of window points that support each vertex
#     (density: support; the reference prunes Open3D's octree sample density: at ground-truth
#     poses F 89.8 % against 94.3 %, ablations/mesh_open3d.yaml);
#   - map.voxel: 0.1 averages the window to one point a 10 cm voxel before Poisson (3.2 M
#     points become 0.34 M: pcl meshes a window in 18 s instead of 30 s, and F rises to
#     94.9 % at ground-truth poses; the reference splats every point:
#     ablations/mesh_full_window.yaml);
#   - mesher.max_distance: surface farther than 1 m from every scan point is trimmed (the
#     reference keeps extrapolated Poisson blobs that the 10 % pruning misses);
#   - fuser.merge: nearest_view merges a wall seen by two windows into one sheet (the
#     reference removes bit-identical duplicates only, so overlapping walls stay doubled);
#   - registration.solver.stop_on_cycle (the solver's default): an estimate that comes back
#     to within 1e-5 of one of its last poses has converged (the reference runs to its 30
#     iterations while a few ray-cast pairs flip between neighbouring triangles; with a
#     5-scan window on the real street clip 12 of 21 frames did:
#     ablations/solver_no_cycle_stop.yaml).
# mesher.threads: 0 runs pcl::Poisson on all cores: 12.2 s a window against 20.5 s on one (2
# cores, idle, 4 windows of the city); the poses move by at most 44 um over 8 windows and the
# mesh by 86 of 254k vertices, and two runs on the same machine gave bit-identical poses. It is
# the one step of the method that can use both cores: each scan registers on the mesh of the
# window ending at the previous scan, whose pose that registration gives, so windows cannot be
# meshed ahead of the odometry without changing the method (puma_async.yaml does, below).
# Use threads: 1 with experiment --workers > 1 (OpenMP threads spinning against each other
# made a window 1.6x slower than one thread), or for results independent of the core count.
# puma_async.yaml meshes in the background (odometry at the sensor's rate).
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
  window: 30            # N: scans in the local map
  min_scans: 30         # the first mesh is of the first N scans, when the bootstrap ends
  remesh_every: 1       # k: re-mesh after every scan, as the reference
  async: false          # true: re-mesh in the background, register on the latest mesh
  voxel: 0.1            # one point a 10 cm voxel in the window before Poisson
  # solver_divide: 6 solves PoissonRecon's finer depths in blocks from depth 6, not pcl's 8:
  # smaller blocks, each with fewer conjugate-gradient iterations, so the city's solves take
  # 13 % less time and the peak RSS (ground-truth poses, re-meshing every 30 scans) on rural
  # 300 falls from 619 to 528 MB; city 300 452 MB (603 before the solve stopped keeping the
  # old mesh beside it); F@10cm within 0.01 points (modules/maps/README.md, "Mesh maps",
  # solver_divide).
  # iso_divide stays at pcl's 8: both at 6 made each solve 1.4-1.5x as long.
  mesher: {type: poisson, backend: pcl, density: support, density_radius: 0.0, depth: 10,
           scale: 1.1, threads: 0, max_distance: 1.0, solver_divide: 6}
  pruner: {type: density_quantile, quantile: 0.1}
  fuser: {type: mesh_window, every: 30, merge: nearest_view, distance: 0.1, normal_angle: 45.0}
  # The global mesh in 32 m tiles: one farther than 60 m from the window's sensor positions
  # (the window meshes points within 50 m) is final, decimated within 1 cm and written to
  # <out>/mesh_tiles/, so memory follows the window, not the drive (modules/maps/README.md,
  # "Compact maps").
  global_mesh: {tile: 32, final_distance: 60, max_error: 0.01, spill: true}
