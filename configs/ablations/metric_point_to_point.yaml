# Metric ablation: point-to-point instead of point-to-plane. Ray casting cannot drive it (each
# target lies on the point's own ray, so p - q measures range only; the pipeline refuses the
# pair), so this ablation also associates the nearest mesh vertex.
base: ../puma.yaml
registration:
  association: {type: nearest_neighbor, max_distance: 1.0}
  metric: {type: point_to_point}
