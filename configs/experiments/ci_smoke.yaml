# The CI-sized experiment: frame-to-map ICP with two registration metrics on 12 frames of the
# simulated city. Run: lidarmesh experiment configs/experiments/ci_smoke.yaml --workers 2
description: point-to-plane vs plane-to-plane frame-to-map ICP, 12 simulated city frames
datasets:
  - name: city12
    simulate: {world: city, sensor: hdl64, frames: 12, seed: 1, ground_truth: {spacing: 0.1}}
base: ../frame_to_map.yaml
grid:
  registration.metric.type: [point_to_plane, plane_to_plane]
metrics: [ate_rmse_m, rpe_t_mean_m, rpe_r_mean_deg, registration_ms, mean_hz, map_bytes,
          accuracy_m, completeness_m, fscore_percent, mean_map_entropy]
map_metrics: {resolution: 0.1, threshold: 0.2}
consistency: {every: 2, samples: 20000}   # the ground-truth-free score, for sequences without
