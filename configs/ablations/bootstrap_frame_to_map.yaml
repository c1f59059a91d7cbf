# ../puma.yaml with the first N = 30 scans (and any lost frame) registered against a voxel map
# of the recent scans instead of the previous scan alone. PUMA's frame-to-frame bootstrap
# leaves a rotation error that every later pose keeps (the local mesh is built at those poses).
# Measured on the 90-frame simulated city (seed 1), re-meshed every 10 scans: rotation error at
# frame 30 0.015 deg against 0.26 deg; global mesh F@10cm 79.6 % (precision 92.1 %) against
# 71.6 % (84.4 %) on the ground truth seen from within 50 m, 56.8 % against 48.6 % on all of
# it, accuracy 3.3 cm against 5.9 cm. With ablations/mesh_all_points.yaml as well: 82.7 % and
# 59.8 %, accuracy 3.5 cm.
base: ../puma.yaml
bootstrap: {map: {type: points, voxel_size: 0.5, max_points_per_voxel: 20, max_range: 100.0}}
