description: two metrics x two voxel sizes on a simulated city and a KITTI-less variant base
datasets:
  - name: city
    simulate: {world: city, sensor: lidar, frames: 4, seed: 1, lidar: {beams: 16, azimuth_steps: 500}}
base: b.yaml
variants:
  - {name: p2pl, overrides: {registration.metric.type: point_to_plane}}
  - {name: tsdf, group: maps, base: c.yaml, overrides: {map.remesh_every: 3}}
grid:
  preprocess.voxel: [0.25, 0.5]
metrics: [ate_rmse_m, registration_ms, map_bytes, mean_map_entropy]
consistency: {every: 2}
layout: {rows: variant, columns: dataset}
curves: [memory.map_bytes, timings.frame_ms]
slurm: {partition: cpu, cpus_per_run: 2}
%%
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.25, map_points: source}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 100.0}
registration:
  association: {type: voxel_hash, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-4}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 1000, max_jump: 0.4}
map: {type: points, voxel_size: 0.5, max_points_per_voxel: 20, max_range: 100.0}
%%
base: d.yaml
map: {type: tsdf, voxel_size: 0.2}
%%
preprocess: {min_range: 2.0, max_range: 100.0, voxel: 0.0}
normals: {type: range_image, width: 1024, height: 64, fov_up: 3.0, fov_down: -25.0, max_range: 50.0}
registration:
  association: {type: ray_cast, max_distance: 1.0}
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-5}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
tracking: {min_correspondences: 1000, max_jump: 0.4}
map:
  type: tsdf
  voxel_size: 0.1
  truncation: 3.0
  weighting: constant
  space_carving: false
  min_weight: 0.5
  prune_every: 0
  remesh_every: 5
  target_range: 50.0
