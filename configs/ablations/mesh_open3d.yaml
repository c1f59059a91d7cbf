# ../puma.yaml with the reference's Poisson: Open3D's PoissonRecon port, pruned on the octree
# sample density it returns, instead of pcl::Poisson pruned on the count of window points
# that support each vertex. Figures: the README's "Mesh maps".
base: ../puma.yaml
map:
  mesher: {backend: open3d, density: octree}
