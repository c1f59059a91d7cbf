# ../puma.yaml with pcl::Poisson (density = input points within two finest cells), pruned and
# trimmed the same way. On a 30-scan simulated city window at depth 10 (lidarmesh bench
# --benchmark_filter=PoissonWindow, one run each) it takes 1.7x the CPU time of Open3D's
# (28.3 s against 16.3 s) and is more accurate: 96.4 % of its surface within 5 cm of the world
# against 91.7 % (trimmed at 1 m; untrimmed 95.2 against 88.1 %), because its density counts
# the scan points that support a vertex. On the 90-frame simulated city (seed 1), re-meshed
# every 10 scans, own poses, its global mesh reaches F@10cm 94.1 % (precision 93.5 %, recall
# 94.8 %), accuracy 3.5 cm, Chamfer-L1 3.5 cm against the ground truth seen from within 50 m
# (../puma.yaml: 89.9 %, 4.0 cm); at ground-truth poses 94.3 %; on seed 2 93.6 %, 3.9 cm
# (../puma.yaml: 87.5 %, 4.8 cm).
base: ../puma.yaml
map:
  mesher: {type: poisson, backend: pcl, density_radius: 0.0}
