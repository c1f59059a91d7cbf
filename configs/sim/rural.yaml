# lidarmesh simulate --config configs/sim/rural.yaml --out DIR
# A country road through rolling hills, trees and farms, like KITTI sequence 04.
seed: 1
frames: 300
world: rural
sensor: hdl64
rural:
  length: 3000.0           # m of road (300 frames need about 400)
  road_width: 7.0
  min_curve_radius: 300.0
  max_grade: 0.04
  terrain_relief: 4.0      # m, hills beside the road
  trees: 25.0              # per 100 m of road
  bushes: 12.0
  house_spacing: 350.0
  pole_spacing: 50.0
lidar:
  range_noise: 0.02
  dropout: 0.01
trajectory:
  max_speed: 12.0
  start_speed: 10.0
ground_truth:
  spacing: 0.05
