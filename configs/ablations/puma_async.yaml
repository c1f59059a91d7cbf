# ../puma.yaml with the meshing in a background thread: each scan registers against the latest
# finished local mesh, so the odometry keeps the sensor's rate while Poisson (seconds a window)
# catches up; jobs still waiting when a newer window arrives are skipped, the global-mesh
# fusions never are. remesh_every: 5 spares the CPU the odometry needs on 2 cores.
base: ../puma.yaml
map:
  remesh_every: 5
  async: true
