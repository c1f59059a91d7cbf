# The CI-sized ../table1.yaml (tests/integration/paper_experiments_test.cpp): 10 frames of the
# city seen by a 16-beam LiDAR of 500 firings a turn (8,000 rays a scan), 5-scan mesh windows at
# Poisson depth 7, map metrics at 5 cm on 200,000 mesh samples. A few seconds on 2 cores.
description: Table I, CI-sized - map accuracy with ground-truth and estimated poses
datasets:
  - name: city
    simulate: {world: city, sensor: lidar, frames: 10, seed: 1,
               lidar: {beams: 16, azimuth_steps: 500, max_range: 50.0},
               ground_truth: {spacing: 0.1, dense_every: 0}}
variants:
  - {name: tsdf_gt, group: ground_truth, base: pipelines/tsdf.yaml,
     overrides: {poses.source: ground_truth, map.remesh_every: 100000}}
  - {name: surfel_gt, group: ground_truth, base: pipelines/surfel.yaml,
     overrides: {poses.source: ground_truth}}
  - {name: points_gt, group: ground_truth, base: pipelines/icp_frame_to_map.yaml,
     overrides: {poses.source: ground_truth, map.voxel_size: 0.05, map.max_points_per_voxel: 1,
                 map.max_range: 0.0}}
  - {name: puma_gt, group: ground_truth, base: pipelines/puma.yaml,
     overrides: {poses.source: ground_truth, map.remesh_every: 5}}
  - {name: ppm_gt, group: ground_truth, base: pipelines/ppm_map.yaml,
     overrides: {poses.source: ground_truth}}
  - {name: tsdf, group: estimated, base: pipelines/tsdf.yaml}
  - {name: surfel, group: estimated, base: pipelines/surfel.yaml}
  - {name: points, group: estimated, base: pipelines/icp_frame_to_map.yaml,
     overrides: {map.voxel_size: 0.05, map.max_points_per_voxel: 1, map.max_range: 0.0}}
  - {name: puma, group: estimated, base: pipelines/puma.yaml}
  - {name: ppm, group: estimated, base: pipelines/ppm_map.yaml}
metrics: [accuracy_m, completeness_m, chamfer_l1_m, precision_percent, recall_percent,
          fscore_percent, far_percent, ate_rmse_m, map_bytes]
map_metrics: {resolution: 0.05, threshold: 0.1, mesh_samples: 200000}
layout: {rows: variant, columns: metric}
