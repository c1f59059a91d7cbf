# PUMA's Table II: odometry per sequence, t_err (%) and r_err (deg/100 m) of the KITTI devkit
# metric: PUMA's ray casting (RC) against nearest-neighbour association (NN), its metric
# ablation (point-to-point, point-to-plane, plane-to-plane), SuMa-style surfels, and
# frame-to-frame / frame-to-map ICP.
#
#   lidarmesh experiment configs/experiments/table2.yaml --workers 1
#   -> results/table2/table.{md,csv,tex}  (rows: method, columns: sequence, one table per metric)
#
# Two simulated sequences of 200 frames (about 200 m each: segments of 100 and 200 m fit):
# the city (urban, like KITTI 07) and the rural road (like KITTI 04). The mesh variants
# re-mesh every 10 scans instead of every scan (a depth-10 Poisson costs 13 to 18 s of CPU
# here): 18 re-meshes a run. Estimated run time on this 2-core machine (shared with other
# work), --workers 1, from the measured Table I and Table III runs before puma.yaml's 10 cm
# voxels (a re-mesh then cost about 20 s): 10 to 12 minutes per mesh run (4 of them per
# sequence) and 1 to 3 minutes per ICP or surfel run, so 1.5 to 2 hours; less now.
#
# KITTI: uncomment the datasets below (the root holds sequences/NN/velodyne and poses/NN.txt)
# and set the variants' bases to configs/kitti/*.yaml for deskewed scans if wanted.
description: PUMA Table II - odometry per sequence, RC vs NN and metric ablation vs ICP
datasets:
  - {name: city, simulate: {world: city, sensor: hdl64, frames: 200, seed: 1,
                            ground_truth: {enabled: false}}}
  - {name: rural, simulate: {world: rural, sensor: hdl64, frames: 200, seed: 1,
                             ground_truth: {enabled: false}}}
  # - {name: kitti00, kitti: /data/kitti, sequence: "00"}
  # - {name: kitti04, kitti: /data/kitti, sequence: "04"}
  # - {name: kitti07, kitti: /data/kitti, sequence: "07"}
variants:
  - {name: puma_rc, base: ../puma.yaml, overrides: {map.remesh_every: 10}}
  - {name: puma_nn, base: ../ablations/association_nearest_neighbor.yaml,
     overrides: {map.remesh_every: 10}}
  - {name: point_to_point, base: ../ablations/metric_point_to_point.yaml,
     overrides: {map.remesh_every: 10}}
  - {name: plane_to_plane, base: ../ablations/metric_plane_to_plane.yaml,
     overrides: {map.remesh_every: 10}}
  - {name: surfel, base: ../baselines/surfel.yaml}
  - {name: icp_frame_to_frame, base: ../baselines/icp_frame_to_frame.yaml}
  - {name: icp_frame_to_map, base: ../baselines/icp_frame_to_map.yaml}
  # Not in the paper: ray casting on the incremental TSDF block mesh, re-meshed every scan.
  - {name: realtime, base: ../realtime.yaml}
metrics: [kitti_t_err_percent, kitti_r_err_deg_per_100m, ate_rmse_m, rpe_t_mean_m,
          registration_ms]
layout: {rows: variant, columns: dataset}
