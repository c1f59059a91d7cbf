# ../puma.yaml meshing every scan point within 50 m, each with its range-image pixel's normal,
# instead of the vertex map (one point per pixel, about half of them), for registration and
# mapping alike. Measured on the 90-frame simulated city (seed 1), both re-meshed every 10
# scans, with their own poses, against the ground truth seen from within 50 m
# (simulate --gt-range 50): F@10cm 81.3 % (precision 90.2 %, recall 74.1 %), accuracy 4.3 cm,
# against 71.6 % and 6.0 cm with the vertex map; against all of the observed surface (up to the
# sensor's 120 m): 56.3 % against 48.6 %. Registration casts 2.3x more rays.
base: ../puma.yaml
normals: {vertex_map: none}
