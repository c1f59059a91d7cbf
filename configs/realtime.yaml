# Real-time frame-to-mesh odometry: PUMA's ray-cast point-to-plane ICP with Huber (Vizzo et
# al. 2021) on map: {type: tsdf_blocks}, an OpenVDB TSDF re-meshed block by block after every
# scan into a per-chunk Embree scene, so each scan registers on a mesh that already holds the
# previous scan (mesh latency 0 scans behind, i.e. the target of scan k holds scans 0..k-1).
#
# Measured at 06c7b8f (this file with convergence 1e-3) on the 2 cores here, idle, city seed 1:
#   lidarmesh bench odometry --config configs/realtime.yaml --frames 150 --no-stage-benchmarks
#     frame 248 ms median (234-264, 3 runs), 382 ms p95 (targets 100 / 150 ms: NOT met, 2.5x);
#     registration 23 ms (4 ICP iterations, p95 15), map 200 ms (integration 72, re-meshing 64,
#     scene commit 55 ms median); CPU 384-443 ms a frame; latency max 0;
#     per-frame error 5.0 mm, 0.010 deg (target 5 mm: met); drift 0.176 % of 133.8 m
#     (target 0.1 %: NOT met); ATE 7.6 cm.
#   At c22c185 (same poses and mesh, byte for byte), idle cores, alternating with the binary
#     before it: frame 177 / 189 ms against 239 ms median, p95 302 / 296 against 379 ms
#     (map 135-150 ms: integration 47-49, re-meshing 46-52, commit 36-40; registration 19-20).
#   lidarmesh simulate --world city --frames 90 --seed 1 --gt-range 50 --out city90
#   lidarmesh run --config configs/realtime.yaml --data city90 --sequence 00 --out rt
#   lidarmesh evaluate map --gt city90/ground_truth.ply --mesh rt/mesh.ply
#     F@10cm 91.7 % (precision 94.3 %, recall 89.2 %; target 94 %: NOT met), accuracy
#     3.54 cm (target 4 cm: met).
# convergence 1e-3 rather than 1e-4: near the optimum the ray-cast pairs flip between two sets
# and the update never falls below 1e-4 (15 of 15 iterations on most frames); at 1e-3 the
# errors are lower (5.0 against 5.8 mm a frame, the same drift) at a quarter of the iterations.
# map.async: true (latency 1 scan) measured 243 against 248 ms here: the frame is CPU-bound on
# 2 cores, so the map is updated in the foreground.
# Where the time goes (perf, map_stats.csv): a scan updates ~1 M TSDF samples (53k rays after
# the 10 cm integration voxel, ~20 samples each: min_cosine 0.3 follows grazing rays up to
# 1 m each way, which is what meshes the road beyond a few metres: recall 64 % -> 89 % at
# ground-truth poses), and a LiDAR scan changes nearly every block in view (5-6k re-meshed a
# scan, half of them ending empty), so re-meshing and the scene rebuild are close to a full
# local rebuild every scan. Where the F-score is lost: 70 % of the missed ground truth lies
# 35-60 m from the path, seen only at long range where the rings are 0.3-0.6 m apart.
# Settings measured against each other (90 frames, F@10cm, own poses unless noted):
#   fill_holes 0 / 1 / 2 / 3 at max_range 50: 90.6 / 91.5 / 91.7 / 91.9 %; fill_holes 2 at
#   max_range 70 / 100: 92.1 / 92.2 % but re-meshes 2.4x the blocks of fill_holes 0;
#   at ground-truth poses, min_cosine 1.0 (projective only) 76.5 %, 0.3 92.0 %; truncation 2
#   with min_cosine 0.5 68 % recall; integration_voxel 0.2: 89.2 %.
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.5}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
registration:
  # Rays cast onto the block mesh (PUMA's association, its 1 m gate); plane-to-plane with the
  # scan's own range-image normals, and a redescending Geman-McClure kernel at 0.1 m. With
  # PUMA's Huber at 0.5 m, pairs near the gate kept up to half their pull: the few dozen that
  # enter and leave the gate between two poses each pulled the estimate back to the other,
  # a two-pose cycle of 2-5 mm steps until the cap (lidarmesh run --icp-trace, icp_trace.csv).
  association: {type: ray_cast, max_distance: 1.0}
  metric: {type: plane_to_plane}
  kernel: {type: geman_mcclure, scale: 0.1}
  # kernel_start 8: the kernel at 0.8 m in the first iteration, halved down to 0.1 m by the
  # fourth, so a poor prediction (a standing start: 1 m off) is pulled in too.
  solver: {max_iterations: 15, convergence: 1.0e-3, kernel_start: 8.0}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 500, max_jump: 0.4}
map:
  type: tsdf_blocks
  voxel_size: 0.1
  truncation: 3.0           # voxels
  weighting: constant
  # Distances along the point normals, rays followed up to 0.6 m each way: the road is meshed
  # beyond a few metres, where the projective band is centimetres thick across it. At 0.3
  # (1 m each way) the grazing rays meshed more road but biased the surfaces they pass near,
  # and the odometry on them drifted 2-3x more; at 1.0 (projective) the road goes.
  min_cosine: 0.5
  min_weight: 0.5
  fill_holes: 0             # 1 interpolated one-sample gaps: 0.2 points of precision lost
  integration_voxel: 0.1    # one ray per 10 cm voxel of the scan (53k of 125k points)
  max_range: 70.0
  remesh_tolerance: 0.03
  scene_chunk: 4
  target_range: 50.0
  threads: 0
  async: false              # true: re-mesh in the background, latency 1 scan (see above)
  hit_normals: interpolated # vertex normals at the hit: ICP converges (facets: it dithers)
  # Memory that follows the sensor, not the drive: blocks farther than 85 m (beyond
  # max_range, target_range and two chunk diagonals: 81.4 m here) leave the TSDF for 32 m
  # mesh tiles; tiles farther than 120 m are decimated within 1 cm and written to
  # <out>/mesh_tiles/ (README, "Compact maps"). The poses are those of a map that keeps every
  # block. 85 against 100 m: peak RSS 558 against 641 MB on city 300 (own poses), poses.txt
  # identical, F@10cm the same (64.49 %, 90.44 % at ground-truth poses).
  evict_distance: 85.0
  global_mesh: {tile: 32, final_distance: 120, max_error: 0.01, spill: true}
