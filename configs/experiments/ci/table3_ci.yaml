# The CI-sized ../table3.yaml: 10 city frames, 16-beam LiDAR, windows of 3 and 5 scans.
description: Table III, CI-sized - ray casting vs mesh sampling
datasets:
  - name: city
    simulate: {world: city, sensor: lidar, frames: 10, seed: 1, ground_truth: {enabled: false},
               lidar: {beams: 16, azimuth_steps: 500, max_range: 50.0}}
base: pipelines/puma.yaml
variants:
  - {name: N3, overrides: {map.window: 3, map.min_scans: 3, bootstrap.scans: 3,
                           map.fuser.every: 3}}
  - {name: N5}
grid:
  registration.association.type: [ray_cast, mesh_sample]
metrics: [kitti_t_err_percent, kitti_r_err_deg_per_100m, ate_rmse_m, registration_ms,
          frame_ms]
layout: {rows: variant, columns: metric}
curves: [timings.registration, map_stats.local_triangles]
