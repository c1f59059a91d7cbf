# ../puma.yaml meshing the range image's vertex map (one point per pixel, about half the scan),
# as the reference does, instead of every scan point within 50 m; registration is the same (it
# uses the vertex map in both). 90-frame simulated city (seed 1), re-meshed every 10 scans, own
# poses, F@10cm against the ground truth seen from within 50 m: 85.4 % (recall 79.3 %) against
# 89.9 % (87.8 %).
base: ../puma.yaml
normals: {vertex_map: scan}
