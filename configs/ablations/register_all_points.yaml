# ../puma.yaml registering every scan point within 50 m instead of the range image's vertex map
# (2.3x more rays; BM_OdometryRegistration/full_scan against /vertex_map). The map is the same
# (both mesh every point). 90-frame simulated city (seed 1), re-meshed every 10 scans: map
# F@10cm 94.7 % against 94.8 %, ATE 1.4 cm against 1.5 cm.
base: ../puma.yaml
normals: {vertex_map: none}
