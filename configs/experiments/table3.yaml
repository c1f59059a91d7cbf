# PUMA's Table III: ray casting (RC) against mesh sampling (MS: the nearest of points sampled
# on the triangles) for the association, t_err, r_err and registration runtime, as the local
# mesh grows: windows of N = 10, 20 and 30 scans (PUMA's N; bootstrap and fusion follow N).
# curves/timings.registration.csv and curves/map_stats.local_triangles.csv show the
# registration time of every frame next to the size of the mesh it ray-casts or samples.
#
#   lidarmesh experiment configs/experiments/table3.yaml --workers 1
#   -> results/table3/table.{md,csv,tex}  (rows: variant, columns: metric, one table a sequence)
#
# 150 frames of the simulated city (about 150 m: the 100 m segments fit), re-meshed every 10
# scans. Measured run time on this 2-core machine (shared with other work), --workers 1:
# 35 minutes, 4.8 to 8.8 minutes a run. Use --workers 1 (the table reports times) on an
# otherwise idle machine: here the load of other work changed the registration times by 2x.
# KITTI: add {name: kitti00, kitti: /data/kitti, sequence: "00", frames: "0:150"}.
description: PUMA Table III - ray casting vs mesh sampling, as the local mesh grows
datasets:
  - {name: city, simulate: {world: city, sensor: hdl64, frames: 150, seed: 1,
                            ground_truth: {enabled: false}}}
base: ../puma.yaml
variants:  # mesh_sample with its defaults: max_distance 1.0 m, 100 samples a square metre
  - {name: N10-ray_cast, overrides: {map.window: 10, map.min_scans: 10, bootstrap.scans: 10,
                                     map.fuser.every: 10, map.remesh_every: 10}}
  - {name: N10-mesh_sample, overrides: {map.window: 10, map.min_scans: 10, bootstrap.scans: 10,
                                        map.fuser.every: 10, map.remesh_every: 10,
                                        registration.association.type: mesh_sample}}
  - {name: N20-ray_cast, overrides: {map.window: 20, map.min_scans: 20, bootstrap.scans: 20,
                                     map.fuser.every: 20, map.remesh_every: 10}}
  - {name: N20-mesh_sample, overrides: {map.window: 20, map.min_scans: 20, bootstrap.scans: 20,
                                        map.fuser.every: 20, map.remesh_every: 10,
                                        registration.association.type: mesh_sample}}
  - {name: N30-ray_cast, overrides: {map.remesh_every: 10}}
  - {name: N30-mesh_sample, overrides: {map.remesh_every: 10,
                                        registration.association.type: mesh_sample}}
  # Not in the paper: ray casting on the incremental TSDF block mesh, re-meshed every scan.
  - {name: realtime, base: ../realtime.yaml}
metrics: [kitti_t_err_percent, kitti_r_err_deg_per_100m, ate_rmse_m, registration_ms,
          frame_ms]
layout: {rows: variant, columns: metric}
curves: [timings.registration, map_stats.local_triangles]
