# PUMA exactly as its reference code builds the map: the scan replaced by its vertex map for
# meshing too, no trimming of Poisson's extrapolated surface, and windows stacked in the global
# mesh with only bit-identical duplicates removed (so a wall seen by two windows is two
# sheets). Compare with ../puma.yaml.
base: ../puma.yaml
normals: {vertex_map: scan}
map:
  mesher: {max_distance: 0.0}
  fuser: {merge: none}
