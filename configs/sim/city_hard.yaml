# lidarmesh simulate --config configs/sim/city_hard.yaml --out DIR
# The city as real drives are and configs/sim/city.yaml is not: motion distortion (per-point
# times), traffic, foliage that returns from inside the crowns or not at all, clutter by the
# curbs a few metres from the sensor, and faster, tighter turns. The street trees' crowns are
# mostly above the HDL-64's +2 deg, so foliage is some 0.3 % of the returns here (2 % on the
# rural road). Keys not given are those of configs/sim/city.yaml (the defaults); see
# modules/sim/*.hpp for what each one means.
seed: 1
frames: 300
world: city
sensor: hdl64
city:
  corner_radius: 5.0       # m, tighter than the default 7
  moving_cars: 6           # cars on the opposite lane (dynamic, not in the ground truth)
  clutter: 8.0             # bins, bollards, posts, benches by the curb per 100 m of street side
lidar:
  range_noise: 0.02        # m, Gaussian
  dropout: 0.01
  motion_distortion: true  # each firing from its own pose, per-point times (deskew them)
  foliage_depth: 0.4       # m, mean (exponential) depth of a return inside a tree crown or bush
  foliage_pass: 0.2        # probability that a ray into a crown or bush returns nothing (a gap)
trajectory:
  max_speed: 14.0            # m/s (default 12)
  start_speed: 10.0          # m/s
  lateral_acceleration: 3.5  # m/s^2 in turns (default 2): the turns taken faster
  acceleration: 2.5          # m/s^2 (default 1.5)
  deceleration: 3.5          # m/s^2 braking (default 2.5)
  # The curvature ramps over 6 m into and out of each turn, as a steering wheel turned at
  # 360 deg/s does at the turns' 4.2 m/s; without it the yaw rate would step from 0 to
  # 48 deg/s within two scans, a motion no car makes (modules/sim/vehicle_trajectory.hpp).
  steering_transition: 6.0   # m
ground_truth:
  spacing: 0.05            # m between ground-truth points
  dense_every: 5
