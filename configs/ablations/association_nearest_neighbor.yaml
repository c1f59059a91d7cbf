# PUMA Table II, "NN": the nearest mesh vertex (with its vertex normal) instead of ray casting.
base: ../puma.yaml
registration:
  association: {type: nearest_neighbor, max_distance: 1.0}
