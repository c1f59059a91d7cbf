# The CI-sized ../table2.yaml: 10 frames of the city and of the rural road, 16-beam LiDAR.
# Too short for a 100 m KITTI segment, so t_err and r_err print "-" and ATE / RPE carry it.
# The metric ablations (point-to-point, plane-to-plane) run the same mesh pipeline as puma_rc
# with another metric stage and are left out here to keep the suite fast; on 10 frames of this
# sparse sensor and depth-7 meshes they drift (ATE 0.17 to 2.3 m, measured), which says more
# about the CI size than about the metrics.
description: Table II, CI-sized - odometry per sequence
datasets:
  - name: city
    simulate: {world: city, sensor: lidar, frames: 10, seed: 1, ground_truth: {enabled: false},
               lidar: {beams: 16, azimuth_steps: 500, max_range: 50.0}}
  - name: rural
    simulate: {world: rural, sensor: lidar, frames: 10, seed: 1, ground_truth: {enabled: false},
               lidar: {beams: 16, azimuth_steps: 500, max_range: 50.0}}
variants:
  - {name: puma_rc, base: pipelines/puma.yaml}
  - {name: puma_nn, base: pipelines/association_nearest_neighbor.yaml}
  - {name: surfel, base: pipelines/surfel.yaml}
  - {name: icp_frame_to_frame, base: pipelines/icp_frame_to_frame.yaml}
  - {name: icp_frame_to_map, base: pipelines/icp_frame_to_map.yaml}
metrics: [kitti_t_err_percent, kitti_r_err_deg_per_100m, ate_rmse_m, rpe_t_mean_m,
          registration_ms]
layout: {rows: variant, columns: dataset}
