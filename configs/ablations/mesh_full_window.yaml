# ../puma.yaml without the 10 cm voxel filter of the window: Poisson splats every point of the
# last N scans (about 3 M in the simulated city instead of 0.34 M), as the reference does.
# Figures: modules/maps/README.md, "Mesh maps".
base: ../puma.yaml
map:
  voxel: 0.0
