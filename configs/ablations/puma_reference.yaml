# PUMA exactly as its reference code runs: the scan replaced by its vertex map for registration
# and meshing alike, a frame-to-frame bootstrap, Open3D's Poisson on every window point pruned
# on its octree density, no trimming of Poisson's extrapolated surface, and windows stacked in
# the global mesh with only bit-identical duplicates removed (so a wall seen by two windows is
# two sheets), and a solver that stops only on a small step, not on a limit cycle (so it runs
# to the cap when the ray-cast pairs flip back and forth). Compare with ../puma.yaml: on the
# 90-frame simulated city (seed 1), re-meshed every 10 scans, map F@10cm 79.6 % (accuracy
# 6.3 cm) against 94.8 % (3.4 cm), ATE 2.3 cm against 1.5 cm.
base: ../puma.yaml
normals: {vertex_map: scan}
bootstrap: {map: {type: last_scan}}
registration: {solver: {stop_on_cycle: false}}
map:
  voxel: 0.0
  mesher: {backend: open3d, density: octree, max_distance: 0.0, threads: 1}
  fuser: {merge: none}
