# ../puma.yaml with PUMA's bootstrap: the first N = 30 scans (and any lost frame) registered
# against the previous scan alone instead of a voxel map of the recent scans. The rotation
# error it leaves stays in every later pose, and in the mesh built at those poses: on the
# 90-frame simulated city (seed 1), re-meshed every 10 scans, 0.12 deg and 13 cm at scan 30
# against 0.008 deg and 2 cm, map F@10cm 64.3 % (precision 63.5 %) against 94.8 % (94.3 %),
# ATE 3.8 cm against 1.5 cm.
base: ../puma.yaml
bootstrap: {map: {type: last_scan}}
