# ../puma.yaml with pcl::Poisson (density = input points within two finest cells). On a 30-scan
# simulated city window at depth 10 (lidarmesh bench --benchmark_filter=PoissonWindow) it takes
# 1.1-1.35x the CPU time of Open3D's and, pruned and trimmed the same way, is more accurate:
# 96.1 % of its surface within 5 cm of the world vs 91.4 % (trimmed at 1 m; untrimmed 94.3 vs
# 87.8 %), because its density counts the scan points that support a vertex.
base: ../puma.yaml
map:
  mesher: {type: poisson, backend: pcl, density_radius: 0.0}
