# PUMA's Table I: map accuracy on the simulated city (the Mai City stand-in), each map against
# the simulator's ground-truth cloud with the Mai City protocol (lidarmesh evaluate map): TSDF,
# surfels, points, PUMA's Poisson mesh and the PPM mesh, first mapped at the ground-truth poses
# (registration skipped: poses.source: ground_truth), then with each pipeline's own odometry.
# Bold marks the best map within each group (ground-truth poses / estimated poses).
#
#   lidarmesh experiment configs/experiments/table1.yaml --workers 1
#   -> results/table1/table.{md,csv,tex}  (rows: map, columns: metric)
#
# 60 frames of the city (about 50 m of street), seed 1. PUMA re-meshes every 10 scans instead
# of every scan (a depth-10 Poisson of the 30-scan window costs 13 to 18 s of CPU here; with
# ground-truth poses only the fused windows, every 30 scans, are meshed); the TSDF with
# ground-truth poses extracts its mesh only at the end. Measured run time on this 2-core
# machine, --workers 1: 7.0 minutes at f3deaf0 - the ten runs 4 s (surfels at ground-truth
# poses) to 92 s (the 5 cm point map registering against itself), then the simulation and the
# ten map evaluations (10^7 samples a mesh).
# Real data: add a dataset with `kitti: PATH, sequence: "00", frames: "0:60", ground_truth:
# CLOUD.ply` (a dense ground-truth cloud in the LiDAR frame of the first scan).
description: PUMA Table I - map accuracy with ground-truth and estimated poses, simulated city
datasets:
  - name: city
    simulate: {world: city, sensor: hdl64, frames: 60, seed: 1, ground_truth: {spacing: 0.05}}
variants:
  - {name: tsdf_gt, group: ground_truth, base: ../baselines/tsdf.yaml,
     overrides: {poses.source: ground_truth, map.remesh_every: 100000}}
  - {name: surfel_gt, group: ground_truth, base: ../baselines/surfel.yaml,
     overrides: {poses.source: ground_truth}}
  - {name: points_gt, group: ground_truth, base: ../baselines/icp_frame_to_map.yaml,
     overrides: {poses.source: ground_truth, map.voxel_size: 0.05, map.max_points_per_voxel: 1,
                 map.max_range: 0.0}}
  - {name: puma_gt, group: ground_truth, base: ../puma.yaml,
     overrides: {poses.source: ground_truth, map.remesh_every: 30}}
  - {name: ppm_gt, group: ground_truth, base: ../ablations/ppm_map.yaml,
     overrides: {poses.source: ground_truth}}
  - {name: tsdf, group: estimated, base: ../baselines/tsdf.yaml}
  - {name: surfel, group: estimated, base: ../baselines/surfel.yaml}
  # The point map keeps everything at 5 cm (the frame-to-map ICP's own map is 0.5 m voxels
  # cropped at 100 m, so its final map would hold only the last 100 m).
  - {name: points, group: estimated, base: ../baselines/icp_frame_to_map.yaml,
     overrides: {map.voxel_size: 0.05, map.max_points_per_voxel: 1, map.max_range: 0.0}}
  - {name: puma, group: estimated, base: ../puma.yaml, overrides: {map.remesh_every: 10}}
  - {name: ppm, group: estimated, base: ../ablations/ppm_map.yaml}
metrics: [accuracy_m, completeness_m, chamfer_l1_m, precision_percent, recall_percent,
          fscore_percent, far_percent, ate_rmse_m, map_bytes]
map_metrics: {resolution: 0.01, threshold: 0.1, truncation_accuracy: 0.2,
              truncation_completeness: 2.0, far_distance: 0.03}
layout: {rows: variant, columns: metric}
