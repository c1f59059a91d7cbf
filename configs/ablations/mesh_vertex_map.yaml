# ../puma.yaml meshing the range image's vertex map (one point per pixel, about half the scan),
# as the reference does, instead of every scan point within 50 m; registration is the same (it
# uses the vertex map in both). 90-frame simulated city (seed 1), re-meshed every 10 scans, own
# poses, F@10cm against the ground truth seen from within 50 m: 91.3 % (recall 88.3 %) against
# 94.8 % (95.3 %).
base: ../puma.yaml
normals: {vertex_map: scan}
