# lidarmesh simulate --config configs/sim/wall.yaml --out DIR
# The PPM paper's experiment (Cahier et al. 2011): a SwissRanger-like ToF camera standing
# 1.3 m in front of a flat wall for 200 frames.
seed: 1
frames: 200
world: wall
sensor: tof
wall:
  distance: 1.3            # m
  width: 4.0
  height: 3.0
tof:
  width: 176
  height: 144
  fov_horizontal: 43.6     # deg (0.25 deg a pixel)
  fov_vertical: 34.6
  relative_noise: 0.01     # sigma = 1 % of the distance
  flying_pixels: 0.3       # chance that a pixel on a depth edge flies (a flat wall has none)
ground_truth:
  spacing: 0.01            # m between ground-truth points
  cell: 0.05               # the observed region follows the field of view to 5 cm
