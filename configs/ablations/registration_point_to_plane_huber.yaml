# Registration ablation: PUMA's own ICP (Vizzo et al. 2021, Sec. III-B, and its reference
# code): point-to-plane with Huber at 0.5 m, stopping at updates below 10 um, instead of
# puma.yaml's plane-to-plane with Geman-McClure at 0.1 m and 0.1 mm.
base: ../puma.yaml
registration:
  metric: {type: point_to_plane}
  kernel: {type: huber, scale: 0.5}
  solver: {max_iterations: 30, convergence: 1.0e-5}
