# ../puma.yaml with the reference's Poisson: Open3D's PoissonRecon port, pruned on the octree
# sample density it returns, instead of pcl::Poisson pruned on the count of window points
# that support each vertex. Figures: modules/maps/README.md, "Mesh maps".
base: ../puma.yaml
map:
  # One thread: Open3D's threaded solver differs by a triangle or two from run to run.
  mesher: {backend: open3d, density: octree, threads: 1}
