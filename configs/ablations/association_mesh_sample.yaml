# PUMA Table III: the nearest of points sampled uniformly on the mesh's triangles instead of
# ray casting.
base: ../puma.yaml
registration:
  association: {type: mesh_sample, max_distance: 1.0, samples_per_m2: 100.0}
