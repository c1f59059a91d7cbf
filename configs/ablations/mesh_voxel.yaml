# ../puma.yaml with the 30-scan window voxel-downsampled to one point per 10 cm before Poisson
# (mean point, mean normal per voxel): fewer points to splat, at the same octree depth.
base: ../puma.yaml
map:
  voxel: 0.1
