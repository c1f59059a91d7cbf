# The solver without its limit-cycle stop (registration.solver.stop_on_cycle: false): only a
# step below the convergence bound ends the iterations, as in PUMA's reference code. Near the
# optimum a few ray-cast pairs flip between neighbouring triangles, the estimate cycles through
# two to five poses 10-700 um apart, and the frame ends at the cap. Compare with ../puma.yaml
# (kitti/puma.yaml with a 5-scan window on ../shared/data/hdl64_street22, lidarmesh run
# --icp-trace): 12 of 21 frames at the cap against 0, the poses within the cycles' size.
base: ../puma.yaml
registration:
  solver: {stop_on_cycle: false}
