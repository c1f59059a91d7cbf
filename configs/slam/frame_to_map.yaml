# Frame-to-map ICP (../frame_to_map.yaml) with loop closure: a keyframe every 2 m, Scan Context
# place recognition (Kim and Kim, IROS 2018), each candidate verified by point-to-plane ICP
# against the candidate's neighbourhood, a pose graph on Ceres with Cauchy loop edges, and the
# point map rebuilt from the keyframes at their corrected poses after each optimisation, so the
# odometry continues against a consistent map. Writes poses_optimized.txt and loops.csv beside
# poses.txt (the online estimate). Every key: modules/loop_closure/README.md.
base: ../frame_to_map.yaml
loop_closure:
  keyframe_distance: 2.0
  optimize_above: 0.05
  rebuild_map: true
  rebuild_radius: 100.0
  detector: {type: scan_context, rings: 20, sectors: 60, max_range: 80.0, candidates: 10,
             max_distance: 0.25, exclude_recent: 50}
  verifier: {type: icp, voxel: 0.5, neighbours: 5, max_distance: 2.0, inlier_distance: 0.3,
             min_inlier_ratio: 0.5, max_rmse: 0.1, max_offset: 3.0, max_offset_per_metre: 0.02}
  optimizer: {type: ceres_pose_graph, loop_loss: cauchy, loop_loss_scale: 1.0}
