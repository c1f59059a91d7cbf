# The PPM paper's wall experiment (Cahier et al. 2011, Sec. 5, Fig. 3): a static ToF camera
# 1.3 m in front of a flat wall for 200 frames; each frame a plane is fitted by least squares to
# the mesh's vertices, and its RMS and correlation coefficient are reported. The PPM's curve
# rises fast and stays stable; the raw per-frame triangulation of the same frame (raw_plane_*,
# in the same run) stays low. Variant `capped` bounds each vertex's observation count at 20
# (a forgetting PPM, which can follow change) against the paper's unbounded estimate.
#
#   lidarmesh experiment configs/experiments/ppm_wall.yaml --workers 2
#   -> results/ppm_wall/curves/map_stats.plane_rms_m.csv (and the correlation, raw and PPM)
#      results/ppm_wall/table.md  after the last frame (rows: variant, columns: metric)
#
# Measured run time on this 2-core machine (shared with other work): 18 s (40 ms a frame).
description: PPM wall - plane fit of the PPM mesh vs raw triangulation over 200 ToF frames
datasets:
  - {name: wall, simulate: {world: wall, sensor: tof, frames: 200, seed: 1,
                            ground_truth: {enabled: false}}}
base: ../ppm_wall.yaml
variants:
  - {name: ppm}
  - {name: capped, overrides: {map.max_observations: 20.0}}
metrics: [plane_rms_m, plane_correlation, raw_plane_rms_m, raw_plane_correlation, frame_ms,
          map_bytes]
layout: {rows: variant, columns: metric}
curves: [map_stats.plane_rms_m, map_stats.plane_correlation, map_stats.raw_plane_rms_m,
         map_stats.raw_plane_correlation]
