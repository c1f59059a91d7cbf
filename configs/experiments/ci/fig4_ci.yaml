# The CI-sized ../fig4.yaml: 10 frames of the city and of the rural road, 16-beam LiDAR.
description: Fig. 4, CI-sized - map memory over frames
datasets:
  - name: city
    simulate: {world: city, sensor: lidar, frames: 10, seed: 1, ground_truth: {enabled: false},
               lidar: {beams: 16, azimuth_steps: 500, max_range: 50.0}}
  - name: rural
    simulate: {world: rural, sensor: lidar, frames: 10, seed: 1, ground_truth: {enabled: false},
               lidar: {beams: 16, azimuth_steps: 500, max_range: 50.0}}
variants:
  - {name: mesh, base: pipelines/puma.yaml,
     overrides: {poses.source: ground_truth, map.remesh_every: 5}}
  - {name: tsdf, base: pipelines/tsdf.yaml,
     overrides: {poses.source: ground_truth, map.remesh_every: 100000}}
  - {name: surfel, base: pipelines/surfel.yaml, overrides: {poses.source: ground_truth}}
  - {name: points, base: pipelines/icp_frame_to_map.yaml,
     overrides: {poses.source: ground_truth, map.max_range: 0.0}}
metrics: [map_bytes, map_bytes_max, mesh_bytes, global_mesh_mb_per_km, peak_rss_bytes, frame_ms]
layout: {rows: variant, columns: dataset}
curves: [memory.map_bytes, memory.global_mesh, map_stats.global_mesh_bytes, memory.process_rss]
