# PUMA Table II metric ablation: point-to-plane (PUMA's metric) instead of puma.yaml's
# plane-to-plane (GICP-style disc covariances), the kernel unchanged.
base: ../puma.yaml
registration:
  metric: {type: point_to_plane}
