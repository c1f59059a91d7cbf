# The PPM paper's wall experiment (Cahier et al. 2011, Sec. 5) as a pipeline: a static ToF
# camera 1.3 m from a flat wall (lidarmesh simulate --config configs/sim/wall.yaml), every
# frame integrated into map: {type: ppm} at the ground-truth pose (the camera does not move, and
# a flat wall leaves ICP free to slide along it). map_stats.csv holds the paper's Fig. 3 curve:
# the plane fit of the mesh's vertices (plane_rms_m, plane_correlation) and of the raw per-frame
# triangulation (raw_plane_*). The PPM's settings are the paper's: continuity 2.5 %, rho = the
# camera's pixel pitch (0.25 deg), no cap on the observation count.
# Registration never runs (poses.source: ground_truth); its stages are the cheapest that fit a
# mesh map (no normals: nearest vertex, point-to-point).
poses: {source: ground_truth}
preprocess: {min_range: 0.1, max_range: 5.0, voxel: 0.0}
normals: {type: none}
registration:
  association: {type: nearest_neighbor, max_distance: 1.0}
  metric: {type: point_to_point}
  kernel: {type: huber, scale: 0.5}
bootstrap: {scans: 0, association: {type: point_map, max_distance: 1.0}}
map:
  type: ppm
  continuity: 0.025
  match_gate: 0.05
  angular_resolution: 0.0
  max_observations: 0.0
  local_radius: 0.0
