# ../puma.yaml with Open3D's Poisson solver instead of pcl::Poisson, still pruned on the
# count of window points that support each vertex. On the 90-frame simulated city, re-meshed
# every 10 scans, own poses: F@10cm 94.0 % (seed 1) and 93.9 % (seed 2), accuracy 3.7 / 3.9 cm,
# against 94.8 / 94.7 % and 3.4 / 3.6 cm with pcl; the map stage took 0.95x pcl's time.
base: ../puma.yaml
map:
  # One thread: Open3D's threaded solver differs by a triangle or two from run to run.
  mesher: {backend: open3d, threads: 1}
