# lidarmesh simulate --config configs/sim/city.yaml --out DIR
# A Mai-City-like town: a 1.2 km block loop driven by a car with KITTI's HDL-64E. Every key is
# optional (the defaults are shown); see modules/sim/*.hpp for what each one means.
seed: 1
frames: 300
world: city
sensor: hdl64
city:
  block_length: 110.0      # street spacing along x [m]
  block_depth: 90.0        # street spacing along y [m]
  street_width: 14.0       # curb to curb: two lanes, two parking lanes
  sidewalk_width: 3.5
  min_floors: 2
  max_floors: 6
  parked_cars: 0.5         # fraction of the parking lanes in use
  tree_spacing: 16.0
  lamp_spacing: 30.0
  moving_cars: 0           # > 0: cars on the opposite lane (dynamic, not in the ground truth)
  clutter: 0.0             # bins, bollards, posts, benches by the curb per 100 m of street side
lidar:
  azimuth_steps: 2000      # 0.18 deg at 10 Hz
  rate: 10.0
  max_range: 120.0
  range_noise: 0.02        # m, Gaussian
  dropout: 0.01
  motion_distortion: false # true: each firing from its own pose, per-point times (deskew them)
  foliage_depth: 0.0       # m, mean (exponential) depth of a return inside a tree crown or bush
  foliage_pass: 0.0        # probability that a ray into a crown or bush returns nothing (a gap)
trajectory:
  max_speed: 12.0          # m/s
  start_speed: 8.0
  sensor_height: 1.73      # m, as KITTI's Velodyne
  steering_transition: 0.0 # m over which the curvature ramps into a turn (0: the road's arcs)
ground_truth:
  spacing: 0.05            # m between ground-truth points
  dense_every: 5           # a 128-beam noise-free pass every 5 frames finds the seen surfaces
