# ../puma.yaml with the meshing in a background thread: each scan registers against the latest
# finished local mesh, so the odometry keeps the sensor's rate while Poisson (seconds a window)
# catches up; jobs still waiting when a newer window arrives are skipped, the global-mesh
# fusions never are. remesh_every: 5 spares the CPU the odometry needs on 2 cores.
# On 2 cores each mesh arrives 50 or more scans after its window: over 150 simulated city
# frames 0.31 % drift and 13.6 mm a frame. map.max_target_age: 10 registers on the bootstrap
# point map instead of a mesh that old (here: always): 0.087 % and 4.0 mm.
base: ../puma.yaml
map:
  remesh_every: 5
  async: true
  # The background meshing on one core: OpenMP threads spinning against the odometry's TBB
  # threads slow both.
  mesher: {threads: 1}
