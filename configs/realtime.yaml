# Real-time frame-to-mesh odometry: each scan is ray-cast onto map: {type: tsdf_blocks}, an
# OpenVDB TSDF re-meshed block by block after every scan into a per-chunk Embree scene, so it
# registers on a mesh that already holds the scans before it (mesh latency 0), with PUMA's
# association (Vizzo et al. 2021) and plane-to-plane under a Geman-McClure kernel.
#
# Measured at 1ef1e00 on 2 idle cores, simulated city (lidarmesh simulate --world city
# --frames 150 --seed S --gt-range 50); modules/registration/README.md, "Frame-to-mesh
# odometry on an incremental mesh", has every target of issue 32 beside these:
#   lidarmesh bench odometry --config configs/realtime.yaml --frames 150 --no-stage-benchmarks
#     frame 73.6 ms median, 105 ms p95 (registration 14 ms, 4 ICP iterations; map 57-62 ms:
#     integration 30, extraction 12, commit 19); drift 0.039 %, ATE 1.7 cm; finish() 3.1 s
#     (1.70-1.85 s at e2df69a: a cheaper decimation check, evictions in 2 x 2 tile groups)
#   seed 2: drift 0.025 %, ATE 1.2 cm; no frame at the 15-iteration cap on either seed
#   lidarmesh evaluate map: F@10cm 84.7 / 84.5 %, precision 93.6 / 92.9 %, accuracy 3.7 /
#     3.4 cm (seeds 1 / 2)
# kitti/realtime.yaml is this file with KITTI's azimuth deskewing.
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
  async: false              # true: re-mesh in the background, latency 1 scan (2 cores: no gain)
  hit_normals: interpolated # vertex normals at the hit: ICP converges (facets: it dithers)
  # Memory that follows the sensor, not the drive: blocks farther than 85 m (beyond
  # max_range, target_range and two chunk diagonals: 81.4 m here) leave the TSDF for 32 m
  # mesh tiles; tiles farther than 120 m are decimated within 1 cm and written to
  # <out>/mesh_tiles/ (modules/maps/README.md, "Compact maps"). The poses are those of a map
  # that keeps every block. 85 against 100 m: peak RSS 558 against 641 MB on city 300 (own
  # poses), poses.txt identical, F@10cm the same (64.49 %, 90.44 % at ground-truth poses).
  evict_distance: 85.0
  global_mesh: {tile: 32, final_distance: 120, max_error: 0.01, spill: true}
