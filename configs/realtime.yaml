# Real-time frame-to-mesh odometry: PUMA's ray-cast point-to-plane ICP with Huber (Vizzo et
# al. 2021) on map: {type: tsdf_blocks}, an OpenVDB TSDF re-meshed block by block after every
# scan into a per-chunk Embree scene, so each scan registers on a mesh that already holds the
# previous scan (mesh latency 0 scans behind, i.e. the target of scan k holds scans 0..k-1).
#
# Measured at ba55a35 on the shared 2 cores (load average 2.5-3.5 from other work, so about
# one core was ours; times are upper bounds), all on the simulated city, seed 1:
#   lidarmesh bench odometry --config configs/realtime.yaml --world city --frames 150 --seed 1
#       --no-stage-benchmarks
#     frame 315 ms median, 613 ms p95 (targets 100 / 150 ms: NOT met); registration 55 ms,
#     map 240 ms (integration 99, re-meshing 87, scene commit 44 ms median); latency max 0;
#     per-frame error 6.7 mm, 0.012 deg (target 5 mm: NOT met); drift 0.19 % of 133.8 m
#     (target 0.1 %: NOT met); ATE 7.8 cm.
#   lidarmesh simulate --world city --frames 90 --seed 1 --gt-range 50 --out city90
#   lidarmesh run --config configs/realtime.yaml --data city90 --sequence 00 --out rt
#   lidarmesh evaluate map --gt city90/ground_truth.ply --mesh rt/mesh.ply
#     F@10cm 91.9 % (precision 94.3 %, recall 89.7 %; target 94 %: NOT met), accuracy
#     3.77 cm (target 4 cm: met); 4.6 mm a frame, ATE 1.7 cm over 81.4 m.
# Where the time goes (perf, map_stats.csv): a scan updates ~1 M TSDF samples (53k rays after
# the 10 cm integration voxel, ~20 samples each: min_cosine 0.3 follows grazing rays up to
# 1 m each way, which is what meshes the road beyond a few metres: recall 64 % -> 89 % at
# ground-truth poses), and a LiDAR scan changes nearly every block in view (4-6k of 5-7k
# blocks with surface), so re-meshing and the scene rebuild are close to a full local
# rebuild every scan. Where the F-score is lost: 70 % of the missed ground truth lies 35-60 m
# from the path, seen only at long range where the rings are 0.3-0.6 m apart.
# Settings measured against each other (90 frames, F@10cm, own poses unless noted):
#   fill_holes 0 / 1 / 2 / 3 at max_range 50: 90.6 / 91.5 / 91.7 / 91.9 %; fill_holes 2 at
#   max_range 70 / 100: 92.1 / 92.2 % but re-meshes 2.4x the blocks of fill_holes 0;
#   at ground-truth poses, min_cosine 1.0 (projective only) 76.5 %, 0.3 92.0 %; truncation 2
#   with min_cosine 0.5 68 % recall; integration_voxel 0.2: 89.2 %.
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.5}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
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
  truncation: 3.0           # voxels
  weighting: constant
  min_cosine: 0.3           # distances along the normals, rays followed up to 1 m each way
  min_weight: 0.5
  fill_holes: 1             # interpolate one-sample gaps (far-range rings)
  integration_voxel: 0.1    # one ray per 10 cm voxel of the scan (53k of 125k points)
  max_range: 70.0
  remesh_tolerance: 0.03
  scene_chunk: 4
  target_range: 50.0
  threads: 0
