# ../../../puma.yaml on the CI experiments' 16-beam sensor: a 5-scan window meshed at depth 7
# when the bootstrap ends and at each fusion (every 5 scans).
base: ../../../puma.yaml
normals: {width: 500, height: 16}   # the 16-beam CI sensor, 500 firings a turn
bootstrap: {scans: 5}
tracking: {min_correspondences: 500}
# One Poisson thread: CI runs two tests at once on 2 cores, and its figures stay independent of
# the machine's core count.
map: {window: 5, min_scans: 5, remesh_every: 5, mesher: {depth: 7, threads: 1}, fuser: {every: 5}}
