# PUMA Table II metric ablation: plane-to-plane (GICP-style disc covariances).
base: ../puma.yaml
registration:
  metric: {type: plane_to_plane}
