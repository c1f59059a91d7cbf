# PUMA's Fig. 4: map memory over frames of PUMA's mesh, the real-time block mesh
# (configs/realtime.yaml: a TSDF near the sensor, mesh tiles behind it), a TSDF, surfels and
# a point map, on an urban (city, like KITTI 07) and a rural (like KITTI 04) simulated
# sequence. The maps are built at the ground-truth poses (poses.source: ground_truth): the
# memory of a map depends on what it integrates, not on how the poses were found, and this
# skips 30 minutes of Poisson re-meshing for the mesh map's odometry. The point map keeps
# every scan (KISS-ICP's 0.5 m voxels of up to 20 points, no range crop): the "points" of the
# figure.
#
#   lidarmesh experiment configs/experiments/fig4.yaml --workers 1
#   -> results/fig4/curves/memory.map_bytes.csv    bytes of each map in memory, per frame
#      results/fig4/curves/memory.global_mesh.csv  the mesh map's global mesh tiles in memory
#      results/fig4/curves/map_stats.global_mesh_bytes.csv
#                                                  its whole global mesh, compact (12 bytes a
#                                                  vertex and a triangle), in memory and spilled
#      results/fig4/curves/memory.process_rss.csv  the process's resident set
#      results/fig4/table.md                       the last frame's bytes, the global mesh per
#                                                  km once decimated, the peak resident set
#
# 300 frames each (about 300 m). Measured run time on this 2-core machine, --workers 1, at
# 4adec88: 14 minutes, of which the mesh map 3.6 (city) and 6.8 (rural) minutes (10 Poisson
# meshes of 30 scans each), the other maps 2 to 74 s each.
description: PUMA Fig. 4 - map memory over frames, mesh vs TSDF vs surfels vs points
datasets:
  - {name: city, simulate: {world: city, sensor: hdl64, frames: 300, seed: 1,
                            ground_truth: {enabled: false}}}
  - {name: rural, simulate: {world: rural, sensor: hdl64, frames: 300, seed: 1,
                             ground_truth: {enabled: false}}}
variants:
  - {name: mesh, base: ../puma.yaml, overrides: {poses.source: ground_truth, map.remesh_every: 30}}
  - {name: realtime, base: ../realtime.yaml, overrides: {poses.source: ground_truth}}
  - {name: tsdf, base: ../baselines/tsdf.yaml,
     overrides: {poses.source: ground_truth, map.remesh_every: 100000}}
  - {name: surfel, base: ../baselines/surfel.yaml, overrides: {poses.source: ground_truth}}
  - {name: points, base: ../baselines/icp_frame_to_map.yaml,
     overrides: {poses.source: ground_truth, map.max_range: 0.0}}
metrics: [map_bytes, map_bytes_max, mesh_bytes, global_mesh_mb_per_km, peak_rss_bytes, frame_ms]
layout: {rows: variant, columns: dataset}
curves: [memory.map_bytes, memory.global_mesh, map_stats.global_mesh_bytes, memory.process_rss]
