# The CI-sized ../ppm_wall.yaml: 20 frames of the ToF camera on the wall.
description: PPM wall, CI-sized - plane fit of the PPM mesh vs raw triangulation
datasets:
  - {name: wall, simulate: {world: wall, sensor: tof, frames: 20, seed: 1,
                            ground_truth: {enabled: false}}}
base: ../../ppm_wall.yaml
variants:
  - {name: ppm}
  - {name: capped, overrides: {map.max_observations: 5.0}}   # 20 in ../ppm_wall.yaml
metrics: [plane_rms_m, plane_correlation, raw_plane_rms_m, raw_plane_correlation, frame_ms,
          map_bytes]
layout: {rows: variant, columns: metric}
curves: [map_stats.plane_rms_m, map_stats.plane_correlation, map_stats.raw_plane_rms_m,
         map_stats.raw_plane_correlation]
