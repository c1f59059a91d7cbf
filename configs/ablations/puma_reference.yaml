# PUMA exactly as its reference code builds the map: no trimming of Poisson's extrapolated
# surface, and windows stacked in the global mesh with only bit-identical duplicates removed
# (so a wall seen by two windows is two sheets). Compare with ../puma.yaml.
base: ../puma.yaml
map:
  mesher: {max_distance: 0.0}
  fuser: {merge: none}
