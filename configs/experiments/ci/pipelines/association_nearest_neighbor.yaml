# ../../../ablations/association_nearest_neighbor.yaml on the CI experiments' 16-beam sensor
# (as puma.yaml here).
base: ../../../ablations/association_nearest_neighbor.yaml
normals: {width: 500, height: 16}   # the 16-beam CI sensor, 500 firings a turn
bootstrap: {scans: 5}
tracking: {min_correspondences: 500}
map: {window: 5, min_scans: 5, remesh_every: 5, mesher: {depth: 7}, fuser: {every: 5}}
